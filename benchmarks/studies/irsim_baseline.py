"""IR-SIM on env-speed's scene: the baseline that ``fleetsim bench env-speed`` measures in the same run.

IR-SIM has been quoted at ~44-76 steps/s for a 5-robot scene on this machine class; on a
shared VM whose speed swings ~2.5x over a day only a figure measured beside ours means
anything, so :func:`measure` rebuilds env-speed's scene in IR-SIM (the optional extra
``baselines``: ``pip install -c constraints.txt -e '.[baselines]'``) and times its steps.

What is the same: the world's static geometry (each of its polygons — walls expanded to
rectangles, boxes, polygons — as one static IR-SIM ``polygon`` obstacle, each circle as a
``circle``; IR-SIM casts beams analytically against their edges, as we do, so no
rasterisation error), the robots' footprints, start poses (fleet_v0's after
``reset(seed)``) and speed/acceleration limits, every scanner with its mount pose, beam
count, field of view, range limits and range noise (IR-SIM takes a list of lidars per
robot), the control period (one step = one scan period) and the random actions (uniform
in [-1, 1]^3 times each robot's top speeds, the same draws as env-speed's). Robots touch
through IR-SIM's ``contact`` collision mode, its stand-in for our rigid-body physics.

What differs (``scene["differences"]``): no EKF, odometry, observation dicts or rewards
(IR-SIM has none: this is the simulator alone, closer to env-speed's GRT cell than to its
EKF one); one kinematic step per period instead of our 4 physics sub-steps; every sweep
is an instantaneous snapshot (ours spread their beams over the 80 ms mirror turn); the
planar speed is clipped per axis, not by its norm. Rendering is off (``headless``).

Why polygons and not IR-SIM's obstacle grid map: the polygons are the world's exact edges
(IR-SIM's sweeps at the start poses lie ~1 cm — the two noise draws — from ours, no beam
off by more than 10 cm), and they were also the faster form here: the same scene from a
0.1 m grid image (one ``map`` object, ~36,000 boundary vertices) stepped at 0.3 steps/s
against 1.6 for the polygons. Either way nearly all of IR-SIM's step is its lidars: each
sweep gathers the edges of every obstacle its 30 m beams touch, object by object in
Python, then casts 541 beams against them in numpy (1,024-edge chunks), 12 times a step.
"""
from __future__ import annotations

import contextlib
import io
import math
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

INSTALL_HINT = "pip install -c constraints.txt -e '.[baselines]'"
WARMUP_STEPS = 5


def require_irsim():
    """The ``irsim`` module, or ImportError naming the extra that installs it."""
    try:
        with contextlib.redirect_stdout(io.StringIO()):    # its backend probing prints to stdout
            import irsim
    except ImportError as err:
        raise ImportError(f"the IR-SIM baseline needs the package 'ir-sim' (the extra 'baselines'): {INSTALL_HINT}"
                          ) from err
    return irsim


def our_start(world: str, fleet, seed: int) -> tuple[list[list[float]], list[np.ndarray]]:
    """fleet_v0 after ``reset(seed=seed)`` (env-speed's start): each robot's (x, y, yaw)
    and the ranges of every sweep taken there (robot order, then mount order)."""
    from fleetsim.envs import fleet_v0
    env = fleet_v0.parallel_env(world=world, robots=tuple(fleet), localization="grt")
    env.reset(seed=seed)
    w = env.episode.world
    poses = [[float(v) for v in r.pose] for r in w.robots]
    ranges = [np.asarray(scan.ranges, float) for scan, _ in w.scan()]
    env.close()
    return poses, ranges


def _shape(footprint) -> dict:
    if footprint.is_circle:
        return {"name": "circle", "radius": footprint.radius}
    return {"name": "polygon", "vertices": footprint.vertices().tolist()}


def _lidars(mover, scanner) -> list[dict]:
    """One IR-SIM ``lidar2d`` per scanner mount, with our S300 model."""
    return [{"name": "lidar2d", "range_min": scanner.range_min_m, "range_max": scanner.range_max_m,
             "angle_range": math.radians(scanner.fov_deg), "number": scanner.beams,
             "scan_time": scanner.rotation_time_s, "noise": scanner.range_noise_std_m > 0,
             "std": scanner.range_noise_std_m, "offset": [m.x, m.y, m.yaw]} for m in mover.scanners]


def _robot(t, pose, scanner) -> dict:
    """Robot type ``t`` at ``pose``; IR-SIM wants a goal, which nothing here steers to."""
    return {"kinematics": {"name": "omni_angular"}, "shape": _shape(t.footprint), "state": list(pose),
            "goal": list(pose), "vel_max": [t.max_speed_mps, t.max_speed_mps, t.max_yaw_rate_rps],
            "vel_min": [-t.max_speed_mps, -t.max_speed_mps, -t.max_yaw_rate_rps],
            "acce": [t.max_accel_mps2, t.max_accel_mps2, t.max_yaw_accel_rps2], "mass": t.mass_kg,
            "sensors": _lidars(t, scanner)}


def _obstacles(spec) -> list[dict]:
    polys = [{"shape": {"name": "polygon", "vertices": pts.tolist()}, "state": [0.0, 0.0, 0.0], "static": True}
             for pts, _, _ in spec.polygons()]
    discs = [{"shape": {"name": "circle", "radius": r}, "state": [float(c[0]), float(c[1]), 0.0], "static": True}
             for c, r, _, _ in spec.circles()]
    return polys + discs


def scene_config(world: str, fleet, poses) -> dict:
    """The IR-SIM world file (as a dict) of ``world`` with ``fleet`` at ``poses``."""
    from fleetsim import worlds
    from fleetsim.sim.movers import robot_type
    from fleetsim.sim.config import preset
    spec, cfg = worlds.load(world), preset("default")
    x0, y0, x1, y1 = (float(v) for v in spec.bounds())
    robots = [_robot(robot_type(name), pose, cfg.scanner) for name, pose in zip(fleet, poses)]
    return {"world": {"width": x1 - x0, "height": y1 - y0, "offset": [x0, y0],
                      "step_time": cfg.period_s, "sample_time": cfg.period_s, "collision_mode": "contact",
                      "control_mode": "auto"},
            "robot": robots, "obstacle": _obstacles(spec)}


def make_env(config: dict, seed: int):
    """A headless IR-SIM environment from ``config`` (IR-SIM reads its worlds from files)."""
    irsim = require_irsim()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "scene.yaml"
        path.write_text(yaml.safe_dump(config, sort_keys=False))
        return irsim.make(str(path), headless=True, log_level="ERROR", seed=seed)


def scans(env) -> list[np.ndarray]:
    """The ranges of every IR-SIM lidar (robot order, then mount order)."""
    return [np.asarray(lidar.get_scan()["ranges"], float) for r in env.robot_list for lidar in r.sensors]


def scan_agreement(ours: list[np.ndarray], theirs: list[np.ndarray]) -> dict:
    """How far IR-SIM's sweeps at the start poses lie from ours (m), over the beams that hit
    something in ours; both add 1 cm range noise, so ~1 cm is agreement."""
    d = np.concatenate([np.abs(a[np.isfinite(a)] - b[np.isfinite(a)]) for a, b in zip(ours, theirs)])
    return {"median_abs_m": float(np.median(d)), "p99_abs_m": float(np.percentile(d, 99)),
            "beams_over_10cm": int(np.sum(d > 0.1)), "beams": int(d.size)}


def describe(config: dict, fleet) -> dict:
    """What :func:`measure` built, and how it differs from env-speed's scene."""
    robots, obstacles = config["robot"], config["obstacle"]
    lidars = [len(r["sensors"]) for r in robots]
    s = robots[0]["sensors"][0]
    return {"robots": list(fleet), "start_poses": [r["state"] for r in robots], "lidars_per_robot": lidars,
            "sweeps": sum(lidars), "beams_per_sweep": s["number"], "fov_deg": round(math.degrees(s["angle_range"]), 3),
            "range_m": [s["range_min"], s["range_max"]], "range_noise_std_m": s["std"],
            "obstacles": {"polygons": sum(o["shape"]["name"] == "polygon" for o in obstacles),
                          "circles": sum(o["shape"]["name"] == "circle" for o in obstacles),
                          "segments": sum(len(o["shape"].get("vertices", ())) for o in obstacles),
                          "form": "one static polygon obstacle per world polygon (exact edges)"},
            "step_time_s": config["world"]["step_time"], "collision_mode": config["world"]["collision_mode"],
            "kinematics": "omni_angular (vx, vy, omega in the body frame)", "rendering": "off (headless)",
            "differences": ["no EKF, odometry, observations or rewards: IR-SIM steps robots and lidars only",
                            "one kinematic step per 80 ms period; ours: 4 pymunk sub-steps",
                            "contacts by IR-SIM's 'contact' mode, not a rigid-body engine",
                            "each sweep an instantaneous snapshot; ours spread the beams over the mirror turn",
                            "planar speed clipped per axis; ours by its norm"]}


def measure(world: str, fleet, steps: int, repeats: int, seed: int) -> dict:
    """Median IR-SIM steps/s over ``repeats`` runs of ``steps`` steps, after warm-up.

    Returns ``{"steps_per_s", "scene", "irsim_version"}`` (``scene``: :func:`describe`
    and the :func:`scan_agreement` at the start); raises ImportError with the install
    command when IR-SIM is not installed."""
    irsim = require_irsim()
    poses, our_ranges = our_start(world, fleet, seed)
    config = scene_config(world, fleet, poses)
    env = make_env(config, seed)
    scene = {**describe(config, fleet), "scan_agreement_at_start": scan_agreement(our_ranges, scans(env))}
    top = np.array([r["vel_max"] for r in config["robot"]])
    rng = np.random.default_rng(seed)
    # env-speed's draws, in its order (steps, then agents), scaled to each robot's top speeds.
    actions = [[rng.uniform(-1, 1, 3).astype(np.float32) for _ in fleet] for _ in range(steps)]
    commands = [[(a * t).reshape(3, 1) for a, t in zip(step, top)] for step in actions]
    for c in commands[:WARMUP_STEPS]:
        env.step(c)
    rates = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for c in commands:
            env.step(c)
        rates.append(steps / (time.perf_counter() - t0))
    env.end(0)
    return {"steps_per_s": float(np.median(rates)), "scene": scene, "irsim_version": irsim.__version__}


def cell(p: dict) -> dict:
    """env-speed's IR-SIM cell: :func:`measure`, or ``steps_per_s`` None and a ``note``
    saying why when IR-SIM is not installed (the study still runs without the extra)."""
    try:
        return measure(p["world"], p["fleet"], p["steps"], p["repeats"], p["seed"])
    except ImportError as err:
        return {"steps_per_s": None, "scene": None, "irsim_version": None, "note": f"not measured: {err}"}
