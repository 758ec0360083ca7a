# Helpers for integration tests: start/stop a real seaway-server on a free loopback port with
# its own temporary data directory. Source this file; it defines start_server, stop_server,
# fail, json_string, expect_error, http_get, metrics_page, metric_value, and expects
# SERVER_BIN, CLIENT_BIN and WORK to be set.

fail() {
  echo "FAIL: $*" >&2
  if [ -f "$WORK/server.log" ]; then
    echo "--- server log ---" >&2
    tail -n 30 "$WORK/server.log" >&2
  fi
  exit 1
}

# start_server DATA_DIR [FLAG...]: starts the server (with the extra flags), waits until it
# answers health checks.
start_server() {
  local data_dir=$1
  shift
  rm -f "$WORK/port"
  "$SERVER_BIN" --listen 127.0.0.1:0 --data-dir "$data_dir" --port-file "$WORK/port" "$@" \
    >>"$WORK/server.log" 2>&1 &
  SERVER_PID=$!
  for _ in $(seq 1 100); do
    if [ -s "$WORK/port" ]; then break; fi
    if ! kill -0 "$SERVER_PID" 2>/dev/null; then fail "server exited at start"; fi
    sleep 0.1
  done
  [ -s "$WORK/port" ] || fail "server did not write its port within 10 s"
  export SEAWAY_SERVER="127.0.0.1:$(cat "$WORK/port")"
  for _ in $(seq 1 50); do
    if "$CLIENT_BIN" --timeout 2 health >/dev/null 2>&1; then return 0; fi
    sleep 0.1
  done
  fail "server at $SEAWAY_SERVER never reported SERVING"
}

# stop_server: SIGTERM, then expects a clean exit (status 0) within 15 s.
stop_server() {
  kill -TERM "$SERVER_PID"
  for _ in $(seq 1 150); do
    if ! kill -0 "$SERVER_PID" 2>/dev/null; then break; fi
    sleep 0.1
  done
  if kill -0 "$SERVER_PID" 2>/dev/null; then
    kill -KILL "$SERVER_PID"
    fail "server ignored SIGTERM for 15 s"
  fi
  wait "$SERVER_PID"
  local rc=$?
  [ "$rc" -eq 0 ] || fail "server exited with status $rc after SIGTERM"
}

# json_string KEY: the first "KEY":"value" string of the JSON on stdin.
json_string() { grep -o "\"$1\":\"[^\"]*\"" | head -n 1 | cut -d'"' -f4; }

# expect_error CODE TEXT ARGS...: `sw ARGS` (the test's client function) fails with CODE and
# its message mentions TEXT.
expect_error() {
  local code=$1 text=$2
  shift 2
  local err
  err=$(sw "$@" 2>&1) && fail "accepted: $*"
  echo "$err" | grep -q "$code" || fail "$*: expected $code, got: $err"
  echo "$err" | grep -q -- "$text" || fail "$*: message does not mention '$text': $err"
}

# http_get PORT PATH: the raw HTTP/1.0 reply (status line, headers, body) of a server on
# loopback, e.g. the metrics page (bash's /dev/tcp: no curl needed).
http_get() {
  exec 3<>"/dev/tcp/127.0.0.1/$1" || fail "cannot connect to port $1"
  printf 'GET %s HTTP/1.0\r\nHost: localhost\r\n\r\n' "$2" >&3
  cat <&3
  exec 3<&-
}

# metrics_page PORT: the Prometheus page of a --metrics-listen port, without carriage returns.
metrics_page() { http_get "$1" /metrics | tr -d '\r'; }

# metric_value PAGE NAME_WITH_LABELS: the sample's value in PAGE (empty if absent).
metric_value() { echo "$1" | grep -v '^#' | grep -F "$2 " | head -n 1 | awk '{print $NF}'; }
