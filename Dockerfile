# One image for every role of docker-compose.yml: the service (with the built dashboard),
# local workers, and Ray head, nodes and driver.
#   docker compose build                                    # every dependency from the lock
#   docker compose build --build-arg TORCH_INDEX_URL=...    # another index for the CPU torch
# The lock (requirements/*.txt, hashes; scripts/lock.sh) holds the CPU build of torch 2.13.0,
# which PyTorch's CPU index serves.

FROM node:20-bookworm-slim AS dashboard
WORKDIR /src/frontend
COPY frontend/package.json frontend/package-lock.json ./
RUN npm ci --no-audit --no-fund --loglevel=error
COPY frontend/ ./
RUN npm run build

FROM python:3.11-slim-bookworm
ARG TORCH_INDEX_URL="https://download.pytorch.org/whl/cpu"
ENV PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    RAY_USAGE_STATS_ENABLED=0
# Offscreen OpenGL (Mesa's software EGL) for video export by workers (worker.render).
RUN apt-get update \
    && apt-get install -y --no-install-recommends libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri \
    && rm -rf /var/lib/apt/lists/*
RUN useradd --create-home --uid 1000 hddrl \
    && mkdir -p /data /secrets /ray-auth \
    && chown hddrl:hddrl /data /secrets /ray-auth
WORKDIR /app
# Dependencies first, so a code change does not reinstall torch.
COPY pyproject.toml README.md ./
COPY requirements/ requirements/
RUN pip install --require-hashes -r requirements/build.txt \
    && pip install --require-hashes --extra-index-url "$TORCH_INDEX_URL" \
        -r requirements/base.txt -r requirements/ray.txt -r requirements/postgres.txt \
    && mkdir -p worker backend && touch worker/__init__.py backend/__init__.py \
    && pip install --no-deps --no-build-isolation -e ".[ray,postgres]" \
    && rm -rf worker backend
COPY alembic.ini ./
COPY migrations/ migrations/
COPY backend/ backend/
COPY worker/ worker/
COPY --from=dashboard /src/frontend/dist frontend/dist
# Editable: the service finds migrations/ and frontend/dist beside its package.
RUN pip install --no-deps --no-build-isolation -e . && python -c "import backend.app, worker.service.ray"
USER hddrl
ENV HDDRL_DATA_DIR=/data
EXPOSE 8000
CMD ["hddrl", "serve", "--host", "0.0.0.0", "--port", "8000"]
