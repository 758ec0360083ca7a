#!/usr/bin/env bash
# The deployment files in deploy/ stay in step with the server: the flags of the Dockerfile's
# entry point and command, the Kubernetes StatefulSet's arguments and the systemd unit's
# ExecStart all parse (seaway-server FLAGS --help exits 0 only when every flag parses), the
# Kubernetes probes use the gRPC health port the server listens on, and nginx accepts
# deploy/nginx/seaway.conf (its replica names replaced by loopback addresses).
# Usage: deploy_config_test.sh SERVER_BIN CLIENT_BIN TEST_DATA_DIR
set -u
SERVER_BIN=$1
DEPLOY="$(dirname "$0")/../../deploy"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

check_flags() {  # check_flags WHAT FLAG...
  local what=$1
  shift
  local out
  out=$("$SERVER_BIN" "$@" --help 2>&1) || fail "$what: seaway-server rejects its flags ($*): $out"
}

# Dockerfile: ENTRYPOINT ["/usr/local/bin/seaway-server", ...] and CMD [...] (JSON arrays).
mapfile -t docker_args < <(python3 - "$DEPLOY/Dockerfile" <<'PY'
import json, re, sys
text = open(sys.argv[1]).read().replace("\\\n", " ")
entry = json.loads(re.search(r"^ENTRYPOINT\s+(\[.*\])\s*$", text, re.M).group(1))
cmd = json.loads(re.search(r"^CMD\s+(\[.*\])\s*$", text, re.M).group(1))
assert entry[0].endswith("seaway-server"), entry
print("\n".join(entry[1:] + cmd))
PY
) || fail "cannot read the Dockerfile's ENTRYPOINT/CMD"
[ ${#docker_args[@]} -gt 0 ] || fail "no Dockerfile arguments"
check_flags Dockerfile "${docker_args[@]}"

# Kubernetes: the StatefulSet's container args, its probes on the grpc port.
mapfile -t k8s_args < <(python3 - "$DEPLOY/k8s/seaway.yaml" <<'PY'
import sys, yaml
docs = list(yaml.safe_load_all(open(sys.argv[1])))
ss = next(d for d in docs if d["kind"] == "StatefulSet")
c = ss["spec"]["template"]["spec"]["containers"][0]
ports = {p["name"]: p["containerPort"] for p in c["ports"]}
listen = c["args"][c["args"].index("--listen") + 1]
assert listen.endswith(":%d" % ports["grpc"]), (listen, ports)
for probe in ("readinessProbe", "livenessProbe"):
    assert c[probe]["grpc"]["port"] == ports["grpc"], probe
svc = next(d for d in docs if d["kind"] == "Service" and d["metadata"]["name"] == ss["spec"]["serviceName"])
assert svc["spec"]["clusterIP"] == "None", "the StatefulSet's Service must be headless"
assert ss["spec"]["volumeClaimTemplates"], "each replica needs its own volume"
print("\n".join(str(a) for a in c["args"]))
PY
) || fail "deploy/k8s/seaway.yaml: malformed or inconsistent (see above)"
# The image's entry point adds --data-dir and --metrics-listen before these.
check_flags "k8s StatefulSet" "${docker_args[@]:0:4}" "${k8s_args[@]}"

# systemd: ExecStart (continued lines joined).
mapfile -t unit_args < <(python3 - "$DEPLOY/seaway-server.service" <<'PY'
import shlex, sys
text = open(sys.argv[1]).read().replace("\\\n", " ")
line = next(l for l in text.splitlines() if l.startswith("ExecStart="))
words = shlex.split(line[len("ExecStart="):])
assert words[0].endswith("seaway-server"), words
print("\n".join(words[1:]))
PY
) || fail "cannot read the unit's ExecStart"
check_flags "systemd unit" "${unit_args[@]}"

# nginx: the proxy config, replica names replaced, inside a minimal main config.
NGINX=$(command -v nginx || ls /usr/sbin/nginx 2>/dev/null)
if [ -n "$NGINX" ]; then
  sed 's/seaway-[0-9]\.seaway/127.0.0.1/' "$DEPLOY/nginx/seaway.conf" >"$WORK/seaway.conf"
  printf 'pid %s/nginx.pid;\nevents {}\nhttp { include %s/seaway.conf; }\n' "$WORK" "$WORK" >"$WORK/nginx.conf"
  out=$("$NGINX" -t -p "$WORK" -e "$WORK/error.log" -c "$WORK/nginx.conf" 2>&1) \
    || fail "nginx rejects deploy/nginx/seaway.conf: $out"
else
  echo "note: nginx not installed; its config was not checked"
fi
echo "PASS"
