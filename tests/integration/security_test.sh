#!/usr/bin/env bash
# Integration test of the port's security (server/server_credentials.h, call_auth.h,
# client/client_channel.h), with certificates made by openssl for this test:
#   - beyond loopback with neither TLS nor a token the server refuses to start (and says why);
#     --allow-insecure-remote starts it with a warning;
#   - a bearer token: calls without it or with a wrong one get UNAUTHENTICATED, health stays
#     open, the right token works, a bad token file stops the start with its name;
#   - mutual TLS: a client with the CA and its certificate works; a plain-text client and a TLS
#     client without a certificate are refused; a client trusting another CA is refused.
# Usage: security_test.sh SERVER_BIN CLIENT_BIN TEST_DATA_DIR
set -u
SERVER_BIN=$1
CLIENT_BIN=$2
WORK=$(mktemp -d)
trap 'kill -KILL ${SERVER_PID:-0} ${OPEN_PID:-0} ${FIRST_PID:-0} 2>/dev/null; rm -rf "$WORK"' EXIT
source "$(dirname "$0")/server_lifecycle.sh"
sw() { "$CLIENT_BIN" --timeout 20 "$@"; }

# --- refusal beyond loopback ---
err=$("$SERVER_BIN" --listen 0.0.0.0:0 --data-dir "$WORK/d0" 2>&1) && fail "an open remote port started"
echo "$err" | grep -q "beyond loopback, and the port identifies no caller.*--allow-insecure-remote" \
  || fail "refusal message: $err"
"$SERVER_BIN" --listen 0.0.0.0:0 --data-dir "$WORK/d0" --allow-insecure-remote \
  --port-file "$WORK/open_port" >"$WORK/open.log" 2>&1 &
OPEN_PID=$!
for _ in $(seq 1 100); do [ -s "$WORK/open_port" ] && break; sleep 0.1; done
[ -s "$WORK/open_port" ] || fail "the --allow-insecure-remote server did not start: $(cat "$WORK/open.log")"
grep -q "warning: open to the network without TLS or authentication" "$WORK/open.log" \
  || fail "no warning at start: $(cat "$WORK/open.log")"
kill -TERM "$OPEN_PID"; wait "$OPEN_PID"

# --- bearer token ---
echo "short" >"$WORK/short_token"
err=$("$SERVER_BIN" --listen 127.0.0.1:0 --data-dir "$WORK/d1" --token-file "$WORK/short_token" 2>&1) \
  && fail "a 5-character token was accepted"
echo "$err" | grep -q "short_token: the token has 5 characters" || fail "short token message: $err"
head -c 24 /dev/urandom | od -An -tx1 | tr -d ' \n' >"$WORK/token"
echo "wrong-token-0123456789abcdef" >"$WORK/wrong_token"
start_server "$WORK/d1" --token-file "$WORK/token"
grep -q "security: plain text (no TLS), bearer token required" "$WORK/server.log" || fail "no security line"
err=$(sw hull list 2>&1) && fail "a call without the token passed"
echo "$err" | grep -q UNAUTHENTICATED || fail "no token: $err"
err=$(sw --token-file "$WORK/wrong_token" hull list 2>&1) && fail "a wrong token passed"
echo "$err" | grep -q UNAUTHENTICATED || fail "wrong token: $err"
sw health >/dev/null || fail "health needs no token"
sw --token-file "$WORK/token" hull add hemi --builtin "hemisphere:radius=1,panels=40" >/dev/null \
  || fail "the right token was refused"
SEAWAY_TOKEN_FILE="$WORK/token" sw hull list | grep -q hemi || fail "the token from SEAWAY_TOKEN_FILE"
stop_server

# --- mutual TLS ---
cd "$WORK"
ssl() { openssl "$@" >/dev/null 2>&1 || fail "openssl $*"; }
ssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj "/CN=seaway test CA" -keyout ca.key -out ca.pem
ssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj "/CN=other CA" -keyout other.key -out other.pem
printf 'subjectAltName=DNS:localhost,IP:127.0.0.1\n' >san.ext
ssl req -newkey rsa:2048 -nodes -subj "/CN=localhost" -keyout server.key -out server.csr
ssl x509 -req -in server.csr -CA ca.pem -CAkey ca.key -CAcreateserial -days 2 -extfile san.ext -out server.pem
ssl req -newkey rsa:2048 -nodes -subj "/CN=seaway client" -keyout client.key -out client.csr
ssl x509 -req -in client.csr -CA ca.pem -CAkey ca.key -CAcreateserial -days 2 -out client.pem
cd - >/dev/null
err=$("$SERVER_BIN" --listen 127.0.0.1:0 --data-dir "$WORK/d2" --tls-cert "$WORK/server.pem" \
  --tls-key "$WORK/san.ext" 2>&1) && fail "a key file that is not PEM was accepted"
echo "$err" | grep -q "tls-key .*san.ext: not a PEM file" || fail "bad key message: $err"
# TLS alone (no token, no client certificates) identifies no caller: refused beyond loopback.
err=$("$SERVER_BIN" --listen 0.0.0.0:0 --data-dir "$WORK/d3" --tls-cert "$WORK/server.pem" \
  --tls-key "$WORK/server.key" 2>&1) && fail "TLS without authentication started beyond loopback"
echo "$err" | grep -q "identifies no caller.*without authentication anyway" || fail "TLS-only message: $err"
# A second server on a data directory in use is refused (the first keeps its files).
"$SERVER_BIN" --listen 127.0.0.1:0 --data-dir "$WORK/d4" --port-file "$WORK/p4" >"$WORK/first.log" 2>&1 &
FIRST_PID=$!
for _ in $(seq 1 100); do [ -s "$WORK/p4" ] && break; sleep 0.1; done
err=$("$SERVER_BIN" --listen 127.0.0.1:0 --data-dir "$WORK/d4" 2>&1) && fail "a second server shared a data directory"
echo "$err" | grep -q "another seaway-server is using it" || fail "second server message: $err"
kill -TERM "$FIRST_PID"; wait "$FIRST_PID"
# start_server's health probe speaks plain text; start by hand and probe with TLS.
rm -f "$WORK/port"
"$SERVER_BIN" --listen 127.0.0.1:0 --data-dir "$WORK/d2" --port-file "$WORK/port" \
  --tls-cert "$WORK/server.pem" --tls-key "$WORK/server.key" --tls-client-ca "$WORK/ca.pem" \
  >>"$WORK/server.log" 2>&1 &
SERVER_PID=$!
for _ in $(seq 1 100); do [ -s "$WORK/port" ] && break; sleep 0.1; done
[ -s "$WORK/port" ] || fail "the TLS server did not start"
export SEAWAY_SERVER="127.0.0.1:$(cat "$WORK/port")"
grep -q "security: TLS with client certificates, no token" "$WORK/server.log" || fail "no TLS security line"
TLS=(--tls-ca "$WORK/ca.pem" --tls-cert "$WORK/client.pem" --tls-key "$WORK/client.key")
ok=0
for _ in $(seq 1 50); do
  if sw "${TLS[@]}" health >/dev/null 2>&1; then ok=1; break; fi
  sleep 0.1
done
[ $ok -eq 1 ] || fail "the TLS client with a certificate could not reach the server: $(sw "${TLS[@]}" health 2>&1)"
sw "${TLS[@]}" hull add hemi --builtin "hemisphere:radius=1,panels=40" >/dev/null || fail "TLS hull add"
sw "${TLS[@]}" hull list | grep -q hemi || fail "TLS hull list"
err=$(sw hull list 2>&1) && fail "a plain-text client reached the TLS port"
echo "$err" | grep -q UNAVAILABLE || fail "plain text against TLS: $err"
err=$(sw --tls-ca "$WORK/ca.pem" hull list 2>&1) && fail "a TLS client without a certificate passed"
echo "$err" | grep -q UNAVAILABLE || fail "no client certificate: $err"
err=$(sw --tls-ca "$WORK/other.pem" --tls-cert "$WORK/client.pem" --tls-key "$WORK/client.key" hull list 2>&1) \
  && fail "a client trusting another CA passed"
echo "$err" | grep -q UNAVAILABLE || fail "wrong CA: $err"
err=$(sw --tls-cert "$WORK/client.pem" --tls-key "$WORK/client.key" hull list 2>&1) && fail "cert without CA"
echo "$err" | grep -q "needs --tls-ca" || fail "cert without CA message: $err"
stop_server
echo "PASS"
