#!/usr/bin/env bash
# Seaway's main job on the embedded defaults, end to end: installs the dependencies, builds,
# starts a local seaway-server with its SQLite file under ./seaway-data, registers the
# built-in fast monohull (PHF) through the client, prints its hydrostatics, stops the server.
# (Later issues extend this to the seakeeping run.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
data_dir="${SEAWAY_DATA_DIR:-seaway-data}"
port_file=$(mktemp)
log_file="$data_dir/server.log"
mkdir -p "$data_dir"
build/bin/seaway-server --listen 127.0.0.1:0 --data-dir "$data_dir" --port-file "$port_file" \
  >>"$log_file" 2>&1 &
server_pid=$!
trap 'kill -TERM $server_pid 2>/dev/null || true; rm -f "$port_file"' EXIT
for _ in $(seq 1 100); do [ -s "$port_file" ] && break; sleep 0.1; done
[ -s "$port_file" ] || { echo "seaway-server did not start; see $log_file" >&2; exit 1; }
export SEAWAY_SERVER="127.0.0.1:$(cat "$port_file")"
echo "seaway-server listening on $SEAWAY_SERVER, data in $data_dir/seaway.sqlite"
build/bin/seaway hull add "PHF (Enlarged Ship Concept)" --builtin phf
kill -TERM "$server_pid"
wait "$server_pid"
trap 'rm -f "$port_file"' EXIT
echo "seaway-server stopped; log in $log_file"
