#!/bin/sh
# gui.sh PARAVIEW PLUGIN_DIR SVX EVENTS.xml: plays EVENTS.xml in the ParaView GUI (its own test
# player, --test-script) with the plugin found through PV_PLUGIN_PATH, as an installed plugin
# is, and settings of its own (no welcome dialog; the user's settings are left alone). The
# events find their data as $PARAVIEW_DATA_ROOT: a folder holding shapes.svx, a label store
# made by svx. The GUI exits non-zero when a check of the events fails.
paraview=$1 plugins=$2 svx=$3 events=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/home/.config/ParaView" "$work/data"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=false\n' > "$work/home/.config/ParaView/ParaView5.11.0.ini"
"$svx" generate shapes "$work/data/shapes.vti" --size 48 > /dev/null || exit 1
"$svx" convert "$work/data/shapes.vti" "$work/data/shapes.svx" --kind labels > /dev/null || exit 1
HOME="$work/home" XDG_CONFIG_HOME="$work/home/.config" PV_PLUGIN_PATH="$plugins" \
  "$paraview" --data-directory="$work/data" --test-script="$events" --exit
