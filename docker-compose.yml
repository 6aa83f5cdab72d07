# The platform on one Docker host: the service on Postgres, N local workers and, with the
# `ray` profile, a Ray cluster (head, nodes, and the driver that keeps worker actors on it).
# Walkthrough, settings and the full study: docs/deploy.md.
#
#   echo "POSTGRES_PASSWORD=$(openssl rand -hex 16)" > .env
#   docker compose up -d --build                          # service + HDDRL_WORKERS local workers
#   docker compose --profile ray up -d --build            # ... and the Ray cluster
#
# Nodes on other machines join the same Ray cluster with the same image (docs/deploy.md).

name: hddrl

x-hddrl: &hddrl
  build: .
  image: hddrl:${HDDRL_TAG:-local}
  init: true  # reaps the engine's environment processes; forwards SIGTERM
  restart: unless-stopped

x-ray-env: &ray-env
  # Every Ray process of the cluster checks the same shared secret.
  RAY_AUTH_MODE: token
  RAY_AUTH_TOKEN_PATH: /ray-auth/token
  RAY_USAGE_STATS_ENABLED: "0"

services:
  postgres:
    image: postgres:16-bookworm
    restart: unless-stopped
    environment:
      POSTGRES_USER: hddrl
      POSTGRES_DB: hddrl
      POSTGRES_PASSWORD: ${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD (hex digits), e.g. in .env}
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "hddrl", "-d", "hddrl"]
      interval: 5s
      timeout: 3s
      retries: 20

  api:
    <<: *hddrl
    command: ["hddrl", "serve", "--host", "0.0.0.0", "--port", "8000"]
    environment:
      HDDRL_DATA_DIR: /data
      HDDRL_TOKEN_FILE: /secrets/token
      HDDRL_DATABASE_URL: postgresql+psycopg://hddrl:${POSTGRES_PASSWORD}@postgres:5432/hddrl
      HDDRL_HEARTBEAT_TIMEOUT_S: ${HDDRL_HEARTBEAT_TIMEOUT_S:-60}
      # Host names the API answers to: "api" for the workers, plus the published names.
      HDDRL_ALLOWED_HOSTS: api,${HDDRL_ALLOWED_HOSTS:-localhost}
      # Every read needs a token: behind Docker's port forwarding (or a proxy on the host)
      # the client address says nothing about who is asking.
      HDDRL_OPEN_LOCAL_READS: "false"
    volumes:
      - data:/data        # artifacts (checkpoints, replays); the database is in Postgres
      - token:/secrets    # the API token, written on first start, read by the workers
    ports:
      - "127.0.0.1:${HDDRL_PORT:-8000}:8000"
    depends_on:
      postgres:
        condition: service_healthy
    healthcheck:
      # From inside the container: /api/health, which is open (it shows only job counts).
      test: ["CMD", "python", "-c",
             "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/api/health', timeout=3)"]
      interval: 5s
      timeout: 5s
      retries: 30
      start_period: 30s
    stop_grace_period: 10s

  worker:
    <<: *hddrl
    command: ["hddrl", "worker", "--server", "http://api:8000", "--token-file", "/secrets/token"]
    volumes:
      - token:/secrets:ro
    depends_on:
      api:
        condition: service_healthy
    deploy:
      replicas: ${HDDRL_WORKERS:-2}
    stop_grace_period: 20s  # a worker checkpoints and hands its job back within 12 s

  ray-head:
    <<: *hddrl
    profiles: [ray]
    # No CPUs: the head only coordinates; actors go to the nodes.
    command:
      - sh
      - -c
      - >-
        [ -s /ray-auth/token ] ||
        python -c 'import secrets; print(secrets.token_hex(32))' > /ray-auth/token &&
        exec ray start --head --port 6379 --num-cpus 0 --include-dashboard false
        --object-store-memory 134217728 --block
    environment: *ray-env
    volumes:
      - ray-auth:/ray-auth
    shm_size: 256m
    healthcheck:
      # The GCS port answers once the head is up.
      test: ["CMD", "python", "-c",
             "import socket; socket.create_connection(('127.0.0.1', 6379), timeout=3)"]
      interval: 5s
      timeout: 10s
      retries: 30
      start_period: 20s

  ray-node:
    <<: *hddrl
    profiles: [ray]
    command: ["ray", "start", "--address", "ray-head:6379", "--num-cpus", "${RAY_NODE_CPUS:-2}",
              "--object-store-memory", "134217728", "--block"]
    environment: *ray-env
    volumes:
      - ray-auth:/ray-auth:ro
    shm_size: 256m
    depends_on:
      ray-head:
        condition: service_healthy
    deploy:
      replicas: ${RAY_NODES:-2}

  ray-driver:
    <<: *hddrl
    profiles: [ray]
    # A node without CPUs whose process keeps RAY_WORKERS worker actors on the cluster. It
    # depends on the nodes, so `docker compose stop` stops it first and its actors get to
    # checkpoint and hand their jobs back before the nodes go.
    command:
      - sh
      - -c
      - >-
        ray start --address ray-head:6379 --num-cpus 0 --object-store-memory 134217728 &&
        exec hddrl ray-workers --address auto --server http://api:8000
        --token-file /secrets/token --num-workers $${RAY_WORKERS}
        --cpus-per-worker $${RAY_CPUS_PER_WORKER}
    environment:
      <<: *ray-env
      RAY_WORKERS: ${RAY_WORKERS:-4}
      RAY_CPUS_PER_WORKER: ${RAY_CPUS_PER_WORKER:-1}
    volumes:
      - ray-auth:/ray-auth:ro
      - token:/secrets:ro
    shm_size: 256m
    depends_on:
      api:
        condition: service_healthy
      ray-head:
        condition: service_healthy
      ray-node:
        condition: service_started
    stop_grace_period: 30s

volumes:
  pgdata:
  data:
  token:
  ray-auth:
