# The routing proxy (Debian 12's nginx with deploy/nginx/seaway.conf), for deploy/k8s.
#   docker build -f deploy/nginx/Dockerfile -t seaway-proxy deploy/nginx
FROM debian:bookworm-slim
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends nginx \
 && rm -rf /var/lib/apt/lists/* /etc/nginx/sites-enabled/default
COPY seaway.conf /etc/nginx/conf.d/seaway.conf
EXPOSE 50051
STOPSIGNAL SIGQUIT
CMD ["nginx", "-g", "daemon off;"]
