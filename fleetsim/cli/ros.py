"""The ROS subcommands of ``fleetsim`` (registered by :func:`add_commands`).

    fleetsim export-bag RUN --format {ros2-sqlite3,ros2-mcap,ros1} --out PATH [--time-offset S]
    fleetsim detect --bag PATH --scan-topics T1[,T2,...] [--pose-topic T | --tf] --out FILE.json
                    [--out-bag PATH [--out-format F]] [--weights W] [--model M] [--map MAP.yaml | --map-topic T]
                    [--max-gap S]
"""
from __future__ import annotations

import json
import sys

from fleetsim.detector.model_kinds import names as model_names

from fleetsim.ros.bagio import FORMATS


def cmd_export_bag(args) -> int:
    from fleetsim.ros.export import export_bag
    result = export_bag(args.run, args.out, args.format, time_offset_s=args.time_offset)
    n = sum(result["messages"].values())
    print(f"wrote {args.out} ({args.format}): {n} messages on {len(result['messages'])} topics")
    return 0


def cmd_detect(args) -> int:
    from fleetsim.ros.detect import DetectConfig, detect_bag
    topics = [t.strip() for t in args.scan_topics.split(",") if t.strip()]
    summary = detect_bag(args.bag, topics, args.out, pose_topic=args.pose_topic, use_tf=args.tf,
                         out_bag=args.out_bag, out_format=args.out_format, weights=args.weights, model=args.model,
                         map_yaml=args.map, map_topic=args.map_topic, config=DetectConfig(max_gap_s=args.max_gap),
                         allow_rate_mismatch=args.allow_rate_mismatch, say=lambda line: print(line, file=sys.stderr))
    print(json.dumps(summary))
    return 0


def add_commands(sub) -> None:
    e = sub.add_parser("export-bag", help="a run (with --record-scans) or recording as a ROS 1 / ROS 2 bag")
    e.add_argument("run", help="directory written by `fleetsim run --record-scans` or `fleetsim record`")
    e.add_argument("--format", default="ros2-sqlite3", choices=FORMATS, help="bag format (default ros2-sqlite3)")
    e.add_argument("--out", required=True, help="new bag path (a directory for ROS 2, a .bag file for ROS 1)")
    e.add_argument("--time-offset", type=float, default=0.0,
                   help="seconds added to every stamp (bag time = simulation time + offset; default 0)")
    e.set_defaults(func=cmd_export_bag)

    d = sub.add_parser("detect", help="run the online detector on the LaserScan topics of a bag")
    d.add_argument("--bag", required=True, help="input bag (ROS 1 .bag file or ROS 2 directory)")
    d.add_argument("--scan-topics", required=True,
                   help="LaserScan topics of one robot, comma separated; fused with their /tf_static transforms")
    d.add_argument("--pose-topic", help="the robot's map pose (PoseWithCovarianceStamped, PoseStamped or Odometry)")
    d.add_argument("--tf", action="store_true", help="take the robot's map pose from tf (map -> base frame)")
    d.add_argument("--out", required=True, help="hypotheses as JSON")
    d.add_argument("--out-bag", help="also write them as a bag (/detections/<class>, PoseWithCovarianceStamped)")
    d.add_argument("--out-format", default="ros2-sqlite3", choices=FORMATS, help="format of --out-bag")
    d.add_argument("--weights", default="shipped", help="'shipped' or a weights file (a network's)")
    d.add_argument("--model", choices=model_names(robots=True),
                   help="detector model (default: cls-points where the robot's map is known, else geom without "
                        "a map; one line on stderr says which)")
    maps = d.add_mutually_exclusive_group()
    maps.add_argument("--map", help="the robot's static map (ROS map_server YAML), read by cls-points and geom")
    maps.add_argument("--map-topic", help="the bag's nav_msgs/OccupancyGrid topic holding that map (default: "
                                          "its only one, or /map)")
    d.add_argument("--max-gap", type=float, default=1.0, help="larger gaps between stamps are time jumps (s)")
    d.add_argument("--allow-rate-mismatch", action="store_true", help="run weights whose input spans scans on a "
                   "bag of another scan rate than they were trained at (more than 5%% apart)")
    d.set_defaults(func=cmd_detect)
