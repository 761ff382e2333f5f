#!/usr/bin/env bash
# Times README's main job on a fresh clone of this checkout's HEAD: `make setup`, then `make run`
# alone (numba compiles on this first run), then `make run` again beside one busy, non-niced
# process with numba's caches cleared (so it compiles too). Writes the seconds as JSON.
#   bash benchmarks/runner/time_make_run.sh benchmarks/results/make-run.json
set -euo pipefail
out=$(realpath -m "${1:?usage: time_make_run.sh OUT.json}")
src=$(git rev-parse --show-toplevel)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
git clone -q "$src" "$dir/fleetsim" && cd "$dir/fleetsim"
clear_caches() { find . -not -path "./.venv/*" -name "*.nb[ic]" -delete; rm -rf runs; }
now() { date +%s.%N; }
t0=$(now); make setup > setup.log 2>&1; t1=$(now)
clear_caches; make run > run-alone.log 2>&1; t2=$(now)
compile=$(grep -ao "compiled in [0-9]* s" run-alone.log | head -1 | grep -o "[0-9]*" || echo null)
clear_caches
python3 -c "while True: pass" & busy=$!
t3=$(now); make run > run-loaded.log 2>&1; t4=$(now)
kill "$busy"
python3 - "$out" "$t0" "$t1" "$t2" "$t3" "$t4" "$compile" "$(git rev-parse HEAD)" <<'PY'
import json, os, platform, sys
out, t0, t1, t2, t3, t4, compile_s, commit = sys.argv[1:]
t0, t1, t2, t3, t4 = map(float, (t0, t1, t2, t3, t4))
json.dump({"command": "make setup; make run (alone); make run beside one busy process", "commit": commit,
           "setup_s": t1 - t0, "run_alone_s": t2 - t1, "run_loaded_s": t4 - t3,
           "first_compile_s": None if compile_s == "null" else float(compile_s), "load_processes": 1,
           "cores": os.cpu_count(), "python": platform.python_version()}, open(out, "w"), indent=1)
print(f"wrote {out}")
PY
