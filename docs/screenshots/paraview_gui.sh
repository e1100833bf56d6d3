#!/bin/sh
# paraview_gui.sh SCRIPT OUT.png [SECONDS [X Y ...]]: runs the ParaView GUI with SCRIPT
# (paraview --script) on a screen of its own (Xvfb, 1400 x 900), waits SECONDS (default 40) for
# it to draw, clicks at the given screen positions (a menu, then one of its entries), saves the
# whole screen as OUT.png and closes it all. Uses the build's plugin (. build/env.sh first) and
# settings of its own (no welcome dialog; the user's settings are left alone).
# PYTHON3 names a Python with NumPy and VTK (default: python3).
script=$1 out=$2 wait=${3:-40}
shift 2
[ $# -gt 0 ] && shift
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
mkdir -p "$work/home/.config/ParaView" "$work/fb"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=false\n' > "$work/home/.config/ParaView/ParaView5.11.0.ini"
export HOME="$work/home" XDG_CONFIG_HOME="$work/home/.config" PV_PLUGIN_PATH=
export SVX_PLUGIN="${SVX_PLUGIN:-$here/../../build/lib/paraview-5.11/plugins/SplitVoxel/SplitVoxel.so}"
export SVX_DATA_DIR="${SVX_DATA_DIR:-$here/../../../shared/data}"
Xvfb -displayfd 3 -ac -screen 0 1400x900x24 -fbdir "$work/fb" 3> "$work/display" 2> "$work/xvfb.log" &
server=$!
until [ -s "$work/display" ]; do sleep 0.2; done
export DISPLAY=":$(cat "$work/display")"
paraview -geometry 1400x900+0+0 --script="$script" > "$work/paraview.log" 2>&1 &
gui=$!
sleep "$wait"
clicks=
while [ $# -ge 2 ]; do clicks="$clicks click $1 $2"; shift 2; done
# shellcheck disable=SC2086 # the clicks are words
[ -n "$clicks" ] && "${PYTHON3:-python3}" "$here/x_input.py" $clicks && sleep 3
"${PYTHON3:-python3}" "$here/xwd_to_png.py" "$work/fb/Xvfb_screen0" "$out"
kill $gui $server
wait $gui $server 2> /dev/null
rm -rf "$work"
