#!/bin/sh
# Start-up benchmark of the graphical host: from process start to the first frame
# the viewer draws on the shipped model (reconsim --benchmark-startup prints it,
# counting from the kernel's start time of the process, so the loading of Qt, VTK
# and the plugins is included). Also the wall time of the whole run, which adds
# the window's teardown.
#
#   tests/gui/bench_startup.sh [BUILD_DIR] [RUNS]      (default build, 5 runs)
#
# Without a display it starts a private Xvfb for the runs.
set -eu
build=${1:-build}
runs=${2:-5}
reconsim="$build/app/reconsim"
[ -x "$reconsim" ] || { echo "no $reconsim (build first)" >&2; exit 1; }

xvfb_pid=""
if [ -z "${DISPLAY:-}" ]; then
  exec 3>&1
  fifo=$(mktemp -u)
  mkfifo "$fifo"
  Xvfb -displayfd 4 -screen 0 1600x1000x24 -nolisten tcp 4>"$fifo" >/dev/null 2>&1 &
  xvfb_pid=$!
  read -r number <"$fifo"
  rm -f "$fifo"
  export DISPLAY=":$number"
fi
cleanup() { [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null; true; }
trap cleanup EXIT

settings=$(mktemp -d)
export XDG_CONFIG_HOME="$settings/config" XDG_DATA_HOME="$settings/data"
export XDG_RUNTIME_DIR="$settings" RECONSIM_RECOVERY_DIR="$settings/recovery"

"$reconsim" --benchmark-startup >/dev/null  # warm the file cache
i=0
while [ "$i" -lt "$runs" ]; do
  start=$(date +%s%N)
  first=$("$reconsim" --benchmark-startup | sed -n 's/first frame after \([0-9.]*\) s/\1/p')
  end=$(date +%s%N)
  echo "run $((i + 1)): first frame ${first} s, whole run $(( (end - start) / 1000000 )) ms"
  i=$((i + 1))
done
rm -rf "$settings"
