# seaway-server and the seaway client on Debian 12, built from this source tree.
#   docker build -f deploy/Dockerfile -t seaway .
#   docker run -v seaway-data:/var/lib/seaway -p 50051:50051 -p 9464:9464 seaway \
#     --listen 0.0.0.0:50051 --token-file /run/secrets/seaway-token ...
# The server refuses to listen beyond loopback without TLS or a token (or
# --allow-insecure-remote, e.g. behind a proxy on a private network): give one in the command.

# --- build: the compiler and the -dev packages (scripts/install-deps.sh's build set) ---
FROM debian:bookworm AS build
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      build-essential cmake pkg-config libeigen3-dev \
      libgrpc++-dev libgrpc-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler \
      libabsl-dev libssl-dev libsqlite3-dev \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . .
# SEAWAY_NATIVE=OFF: the image runs on CPUs other than the build machine's.
RUN cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSEAWAY_NATIVE=OFF \
      -DSEAWAY_BUILD_TESTS=OFF -DSEAWAY_BUILD_BENCHMARKS=OFF \
 && cmake --build build -j"$(nproc)" --target seaway-server seaway

# --- runtime: the shared libraries only (ldd of both binaries), a non-root user ---
FROM debian:bookworm-slim
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libabsl20220623 libc-ares2 libgomp1 libgrpc++1.51 libgrpc29 libprotobuf32 libre2-9 \
      libsqlite3-0 libssl3 ca-certificates \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --home-dir /var/lib/seaway --shell /usr/sbin/nologin seaway \
 && mkdir -p /var/lib/seaway && chown seaway:seaway /var/lib/seaway
COPY --from=build /src/build/bin/seaway-server /src/build/bin/seaway /usr/local/bin/
USER seaway
VOLUME ["/var/lib/seaway"]
EXPOSE 50051 9464
# SIGTERM: stop taking requests, finish within 10 s (server/main.cc).
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/seaway-server", "--data-dir", "/var/lib/seaway", \
            "--metrics-listen", "0.0.0.0:9464"]
CMD ["--listen", "127.0.0.1:50051"]
