#!/usr/bin/env bash
# isolated.sh NAME CMD...: runs CMD in a private network namespace cw-NAME with only
# loopback (up, multicast on) and a private /dev/shm, so a benchmark or a run of the suite
# neither hears nor disturbs other DDS programs on the host; the namespace is deleted
# afterwards. Root only (ip netns). Used by the benchmark commands in docs/benchmarks.md.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: scripts/isolated.sh NAME CMD..." >&2; exit 2; }
name="cw-$1"; shift
ip netns add "$name"
trap 'ip netns delete "$name" 2>/dev/null || true' EXIT
ip netns exec "$name" ip link set lo up
ip netns exec "$name" ip link set lo multicast on
ip netns exec "$name" unshare --mount --propagation private \
  bash -c 'mount -t tmpfs -o size=2g tmpfs /dev/shm && exec "$@"' _ "$@"
