#!/usr/bin/env bash
# Integration test of the scale-out set-up (deploy/nginx/seaway.conf): three seaway-server
# replicas and Debian's nginx on loopback, the replicas in place of the config's upstream
# servers. A small sweep through the proxy must build each (hull, speed)'s tables on exactly one
# replica and keep its runs there, and every result must be retrievable through the proxy with
# its routing key; a second sweep is answered entirely from the stores.
# Skipped (exit 0 with a note) when nginx is not installed; scripts/install-deps.sh installs it.
# Usage: scale_out_test.sh SERVER_BIN CLIENT_BIN TEST_DATA_DIR
set -u
SERVER_BIN=$1
CLIENT_BIN=$2
NGINX=$(command -v nginx || ls /usr/sbin/nginx 2>/dev/null)
if [ -z "$NGINX" ]; then echo "SKIP: nginx not installed"; exit 0; fi
WORK=$(mktemp -d)
PIDS=()
cleanup() {
  # nginx's master stops its workers on SIGTERM (SIGKILL would orphan them).
  if [ -n "${NGINX_PID:-}" ]; then
    kill -TERM "$NGINX_PID" 2>/dev/null
    for _ in $(seq 1 50); do kill -0 "$NGINX_PID" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$NGINX_PID" 2>/dev/null
  fi
  for p in "${PIDS[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${PIDS[@]}"; do wait "$p" 2>/dev/null; done
  rm -rf "$WORK"
}
trap cleanup EXIT
source "$(dirname "$0")/server_lifecycle.sh"  # its helpers; fail is this test's own (below)
fail() {
  echo "FAIL: $*" >&2
  for f in "$WORK"/replica*.log "$WORK/nginx/error.log"; do
    [ -f "$f" ] && { echo "--- $f ---" >&2; tail -n 15 "$f" >&2; }
  done
  exit 1
}
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
CONF="$(dirname "$0")/../../deploy/nginx/seaway.conf"
[ -f "$CONF" ] || fail "no $CONF"

# --- three replicas, each with its own data directory ---
PORTS=()
for i in 0 1 2; do
  "$SERVER_BIN" --listen 127.0.0.1:0 --data-dir "$WORK/data$i" --port-file "$WORK/port$i" \
    --metrics-listen 127.0.0.1:0 --metrics-port-file "$WORK/mport$i" >"$WORK/replica$i.log" 2>&1 &
  PIDS+=($!)
done
for i in 0 1 2; do
  for _ in $(seq 1 100); do [ -s "$WORK/port$i" ] && [ -s "$WORK/mport$i" ] && break; sleep 0.1; done
  [ -s "$WORK/port$i" ] || fail "replica $i did not start"
  PORTS+=("$(cat "$WORK/port$i")")
done

# --- nginx with the deploy config, the replicas in place of its upstream servers ---
mkdir -p "$WORK/nginx"
PROXY_PORT=$(free_port)
sed -e "s/server seaway-0.seaway:50051/server 127.0.0.1:${PORTS[0]}/" \
    -e "s/server seaway-1.seaway:50051/server 127.0.0.1:${PORTS[1]}/" \
    -e "s/server seaway-2.seaway:50051/server 127.0.0.1:${PORTS[2]}/" \
    -e "s/listen 50051 http2;/listen 127.0.0.1:${PROXY_PORT} http2;/" "$CONF" >"$WORK/nginx/seaway.conf"
grep -c "server 127.0.0.1:" "$WORK/nginx/seaway.conf" | grep -q '^3$' || fail "the config's upstream lines did not match"
cat >"$WORK/nginx/nginx.conf" <<CONF
daemon off;
worker_processes 1;
pid $WORK/nginx/nginx.pid;
error_log $WORK/nginx/error.log warn;
events { worker_connections 256; }
http {
  access_log off;
  client_body_temp_path $WORK/nginx/body;
  proxy_temp_path $WORK/nginx/proxy;
  fastcgi_temp_path $WORK/nginx/fastcgi;
  uwsgi_temp_path $WORK/nginx/uwsgi;
  scgi_temp_path $WORK/nginx/scgi;
  include $WORK/nginx/seaway.conf;
}
CONF
"$NGINX" -p "$WORK/nginx" -e "$WORK/nginx/error.log" -c "$WORK/nginx/nginx.conf" \
  >"$WORK/nginx/stdout.log" 2>&1 </dev/null &
NGINX_PID=$!
export SEAWAY_SERVER="127.0.0.1:$PROXY_PORT"
sw() { "$CLIENT_BIN" --timeout 120 "$@"; }
ok=0
for _ in $(seq 1 50); do
  if sw health >/dev/null 2>&1; then ok=1; break; fi
  sleep 0.1
done
[ $ok -eq 1 ] || fail "the proxy at $SEAWAY_SERVER did not answer health"

# --- a small sweep through the proxy: 4 speeds x 2 sea states ---
SPEEDS=(1.5 2 2.5 3)
HULL_ARGS=(--builtin "wigley:model=III,panels=100" --gyradius 0.3,0.75,0.75)
RUN_ARGS=(--heading 180 --jonswap-grid hs=0.02,0.04,tp=1.5 --duration 4 --dt 0.05 --memory-steps 40)
out=$(sw sweep w3 "${HULL_ARGS[@]}" --speed-kn "$(IFS=,; echo "${SPEEDS[*]}")" "${RUN_ARGS[@]}" \
  --concurrency 3 --out "$WORK/summary.csv") || fail "sweep: $out"
rows=$(grep -c '^[0-9]' "$WORK/summary.csv")
[ "$rows" -eq 8 ] || fail "summary has $rows rows, expected 8: $(cat "$WORK/summary.csv")"
HULL=$(grep '^# seaway sweep: hull' "$WORK/summary.csv" | sed 's/.*hull \([0-9a-f]*\);.*/\1/')
[ ${#HULL} -eq 64 ] || fail "no hull id in the summary header"

# Tables: each speed's built on exactly one replica, the replicas' counts adding up.
total=0
for i in 0 1 2; do
  built=$(metric_value "$(metrics_page "$(cat "$WORK/mport$i")")" seaway_tables_built_total)
  total=$((total + built))
done
[ "$total" -eq ${#SPEEDS[@]} ] || fail "$total table builds over the replicas, expected one per speed (${#SPEEDS[@]})"
for v in "${SPEEDS[@]}"; do
  holders=0
  for i in 0 1 2; do
    list=$("$CLIENT_BIN" --server "127.0.0.1:${PORTS[$i]}" --json runs list 2>/dev/null) || fail "runs list on replica $i"
    # speed_m_s of v knots (1 kn = 0.514444 m/s), 4 decimals, as runs list prints it
    ms=$(awk -v k="$v" 'BEGIN { printf "%.4f", k * 1852 / 3600 }')
    n=$(echo "$list" | grep -o '"speed_m_s":[0-9.]*' | awk -F: -v m="$ms" '{ if (sprintf("%.4f", $2) == m) c++ } END { print c + 0 }')
    if [ "$n" -gt 0 ]; then
      holders=$((holders + 1))
      [ "$n" -eq 2 ] || fail "replica $i holds $n runs at $v kn, expected both sea states"
    fi
  done
  [ "$holders" -eq 1 ] || fail "$v kn: runs on $holders replicas, expected exactly one"
done
used=0
for i in 0 1 2; do
  [ -n "$(find "$WORK/data$i/tables" -name '*.smt' 2>/dev/null)" ] && used=$((used + 1))
done
echo "tables on $used of 3 replicas"

# Every result is retrievable through the proxy with its routing key.
grep '^[0-9]' "$WORK/summary.csv" | while IFS=, read -r speed heading hs tp run rest; do
  key="${HULL}@${speed}kn"
  shown=$(sw --routing-key "$key" runs show "$run" 2>&1) || fail "runs show $run via the proxy ($key): $shown"
  echo "$shown" | grep -q "${run:0:12}" || fail "runs show $run: $shown"
done || exit 1

# A second sweep into a new summary: every run from the stores, no new tables.
out=$(sw sweep w3 "${HULL_ARGS[@]}" --speed-kn "$(IFS=,; echo "${SPEEDS[*]}")" "${RUN_ARGS[@]}" \
  --concurrency 3 --out "$WORK/again.csv") || fail "second sweep: $out"
[ "$(echo "$out" | grep -c 'from the store')" -eq 8 ] || fail "second sweep recomputed: $out"
cut -d, -f1-5 "$WORK/summary.csv" | grep '^[0-9]' | sort >"$WORK/a"
cut -d, -f1-5 "$WORK/again.csv" | grep '^[0-9]' | sort >"$WORK/b"
cmp -s "$WORK/a" "$WORK/b" || fail "the second sweep's run ids differ"
# The summary records the shared settings: a sweep with others does not resume into it.
err=$(sw sweep w3 "${HULL_ARGS[@]}" --speed-kn 2 --heading 180 --jonswap-grid hs=0.02,tp=1.5 \
  --duration 5 --dt 0.05 --memory-steps 40 --out "$WORK/summary.csv" 2>&1) && fail "resumed a summary of other settings"
echo "$err" | grep -q "holds a sweep with other settings" || fail "other settings: $err"
echo "PASS"
