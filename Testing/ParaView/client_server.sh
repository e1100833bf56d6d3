#!/bin/sh
# client_server.sh RANKS PVSERVER PVPYTHON SCRIPT ARGS...: starts PVSERVER on a free port of
# localhost (on RANKS MPI processes when more than 1), runs "PVPYTHON SCRIPT PORT ARGS..." as its
# client, and stops the server. The
# whole run is tried again (up to 5 times in all: the client and the server each open one, so a
# try fails about three times in ten) when an X connection could not be opened
# (see pvbatch_retrying.sh), or when the client found the server unable to render ("require
# remote rendering which, however, is not available": then ParaView's own representations come
# out as empty as ours, seen once in a loaded CI run); any other outcome is reported as it is.
# The server logs each Split Voxel frame (SVX_LOG_FRAMES): the run fails unless every rank drew
# one that loaded bricks.
ranks=$1 server=$2 client=$3 script=$4
shift 4
log=$(mktemp)
trap 'rm -f "$log" "$log.server"' EXIT
for try in 1 2 3 4 5; do
  port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("localhost", 0)); print(s.getsockname()[1])')
  if [ "$ranks" -gt 1 ]; then
    SVX_LOG_FRAMES=1 mpirun --allow-run-as-root --oversubscribe -x SVX_LOG_FRAMES -np "$ranks" "$server" \
      --server-port="$port" > "$log.server" 2>&1 &
  else
    SVX_LOG_FRAMES=1 "$server" --server-port="$port" > "$log.server" 2>&1 &
  fi
  pid=$!
  waited=0
  until grep -q "Accepting connection" "$log.server" || [ $waited -ge 240 ] || ! kill -0 $pid 2>/dev/null; do
    sleep 0.5
    waited=$((waited + 1))
  done
  "$client" "$script" "$port" "$@" > "$log" 2>&1
  status=$?
  kill $pid 2>/dev/null
  wait $pid 2>/dev/null
  if ! grep -q -e "bad X server connection" -e "require remote rendering which, however, is not available" \
    "$log" "$log.server"; then
    break
  fi
  echo "pvpython or pvserver could not open an X connection or render (try $try of 5)" >&2
done
cat "$log"
echo "--- the server:"
cat "$log.server"
rank=0
while [ $status -eq 0 ] && [ $rank -lt "$ranks" ]; do
  if ! grep -q "splitvoxel frame: rank $rank of $ranks, .* [1-9][0-9]* bricks loaded so far" "$log.server"; then
    echo "rank $rank of $ranks drew no frame that loaded bricks" >&2
    status=1
  fi
  rank=$((rank + 1))
done
exit $status
