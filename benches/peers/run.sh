#!/usr/bin/env bash
# pathmodes next to OMPL 1.5.2 (SPARS, SPARStwo, PRM, RRTConnect) on the same SE(2) and
# SE(3) problems: worlds/se2-nine-discs.toml (M = 1000) and worlds/se3-bug-trap.toml
# (M = 300), same bounds, metric, robot box, obstacles and collision resolution.
#
# usage: benches/peers/run.sh [--runs N] [--time-limit SECONDS] [--json OUT]
#
# Installs Debian's libompl-dev when it is missing (apt-get, with sudo unless root),
# builds the harness (ompl_peers.cpp) and pathmodes (release), runs every planner N times
# (seeds 1..N, ours and theirs interleaved so that both see the same machine load) and
# prints medians with the ratios ours / theirs. --json writes
# {"rows": [{"problem", "planner", "time_s", "vertices", "first_path_s", "length"}],
#  "speedups": {"<problem>_<planner>_<roadmap|first_path>": their time / our time}}.
set -euo pipefail

runs=5
time_limit=30
json=""
while [ $# -gt 0 ]; do
    case "$1" in
        --runs) runs="$2"; shift 2 ;;
        --time-limit) time_limit="$2"; shift 2 ;;
        --json) json="$2"; shift 2 ;;
        -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
        *) echo "Error: unknown argument $1 (see --help)" >&2; exit 2 ;;
    esac
done

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
out="$root/target/peers"
mkdir -p "$out"

if [ ! -f /usr/include/ompl-1.5/ompl/geometric/planners/prm/SPARS.h ]; then
    sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    $sudo apt-get update
    $sudo apt-get install -y libompl-dev
fi

# OMPL's pkg-config file is broken in Debian: the flags are spelled out.
g++ -O2 -std=c++14 -Wall -Wextra -Werror -I/usr/include/ompl-1.5 -I/usr/include/eigen3 \
    "$here/ompl_peers.cpp" -o "$out/ompl_peers" -lompl -lpthread
(cd "$root" && cargo build --release --quiet --bin pathmodes)
pathmodes="$root/target/release/pathmodes"

# problem key, world file, M
problems=("se2 worlds/se2-nine-discs.toml 1000" "se3 worlds/se3-bug-trap.toml 300")
rm -f "$out"/*.jsonl
for entry in "${problems[@]}"; do
    read -r key file m <<<"$entry"
    python3 "$here/problem.py" "$root/$file" "$m" >"$out/$key.txt"
    for seed in $(seq 1 "$runs"); do
        echo "$key seed $seed: pathmodes" >&2
        "$pathmodes" bench roadmap "$root/$file" --max-failures "$m" --runs 1 --seed "$seed" \
            --time-limit "$time_limit" --json "$out/$key-ours.json" >/dev/null 2>&1
        python3 -c 'import json,sys; print(json.dumps(json.load(open(sys.argv[1]))))' \
            "$out/$key-ours.json" >>"$out/$key-ours.jsonl"
        for planner in spars spars2 prm rrtconnect; do
            echo "$key seed $seed: OMPL $planner" >&2
            "$out/ompl_peers" "$out/$key.txt" "$planner" "$seed" "$time_limit" >>"$out/$key-ompl.jsonl"
        done
    done
done
python3 "$here/summarize.py" "$out" "$time_limit" ${json:+"$json"}
