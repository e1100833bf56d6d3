#!/bin/sh
# Runs pvbatch (or pvpython) with the given arguments, again (up to 5 times in all) when it aborts
# with "bad X server connection": on Xvfb, Debian 12's pvbatch fails to open its second X
# connection about once in six runs, even against a server that has been up for a while
# (strace shows the connect succeed and XOpenDisplay fail after it). Any other outcome, pass
# or fail, is reported as it is.
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for try in 1 2 3 4 5; do
  "$@" > "$log" 2>&1
  status=$?
  if ! grep -q "bad X server connection" "$log"; then
    break
  fi
  echo "pvbatch could not open its X connection (try $try of 5)" >&2
done
cat "$log"
exit $status
