#!/bin/sh
# paraview_gui.sh SCRIPT OUT.png [SECONDS]: runs the ParaView GUI on a private Xvfb screen of
# 1400 x 900 with SCRIPT (paraview --script), waits SECONDS (default 40) for it to draw, saves
# the whole screen as OUT.png and closes it. Uses the build's plugin (. build/env.sh first) and
# a settings folder of its own (no welcome dialog; the user's settings untouched).
script=$1 out=$2 wait=${3:-40}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/home/.config/ParaView" "$work/fb"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=false\n' > "$work/home/.config/ParaView/ParaView5.11.0.ini"
export HOME="$work/home" XDG_CONFIG_HOME="$work/home/.config" PV_PLUGIN_PATH=
export SVX_PLUGIN="${SVX_PLUGIN:-$here/../../build/lib/paraview-plugins/SplitVoxel/SplitVoxel.so}"
export SVX_DATA_DIR="${SVX_DATA_DIR:-$here/../../../shared/data}"
xvfb-run -a -s "-screen 0 1400x900x24 -fbdir $work/fb" paraview -geometry 1400x900+0+0 --script="$script" \
  > "$work/paraview.log" 2>&1 &
sleep "$wait"
python3 "$here/xwd_to_png.py" "$work/fb/Xvfb_screen0" "$out"
pkill -f -- "--script=$script"
wait
