#!/usr/bin/env bash
# with-pvserver.sh PVSERVER RANKS PORT COMMAND...: runs PVSERVER on RANKS MPI
# ranks on PORT and, once it listens, COMMAND (at most 10 minutes); the server
# stops with it and its log is printed. Exits with COMMAND's status.
# Readiness comes from the server's own "Accepting connection(s)" line: a
# probe connection would be a client that fails pvserver's handshake.
# (A script and not a shell function: xvfb-run's /bin/sh drops exported
# bash functions.)
set -u
pvserver=$1 ranks=$2 port=$3
shift 3
log=$(mktemp)
mpiexec -np "$ranks" "$pvserver" --server-port="$port" --force-offscreen-rendering >"$log" 2>&1 &
server=$!
for _ in $(seq 120); do
  grep -q "Accepting connection" "$log" && break
  sleep 0.5
done
timeout -k 10 600 "$@"
status=$?
kill "$server" 2>/dev/null
wait "$server" 2>/dev/null
cat "$log"
rm -f "$log"
[ "$status" -eq 124 ] && echo "with-pvserver.sh: '$1' did not finish within 10 minutes" >&2
exit "$status"
