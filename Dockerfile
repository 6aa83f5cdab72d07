# One image for every role of docker-compose.yml: the service (with the built dashboard),
# local workers, and Ray head, nodes and driver.
#   docker compose build                                    # PyPI's torch (a CUDA build, large)
#   docker compose build --build-arg TORCH_INDEX_URL=...    # an index with a CPU-only build

FROM node:20-bookworm-slim AS dashboard
WORKDIR /src/frontend
COPY frontend/package.json frontend/package-lock.json ./
RUN npm ci --no-audit --no-fund --loglevel=error
COPY frontend/ ./
RUN npm run build

FROM python:3.11-slim-bookworm
ARG TORCH_INDEX_URL=""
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
RUN if [ -n "$TORCH_INDEX_URL" ]; then \
        pip install "torch==2.13.0" --index-url "$TORCH_INDEX_URL"; \
    fi \
    && mkdir -p worker backend && touch worker/__init__.py backend/__init__.py \
    && pip install -e ".[ray,postgres]" \
    && rm -rf worker backend
COPY alembic.ini ./
COPY migrations/ migrations/
COPY backend/ backend/
COPY worker/ worker/
COPY --from=dashboard /src/frontend/dist frontend/dist
# Editable: the service finds migrations/ and frontend/dist beside its package.
RUN pip install --no-deps -e . && python -c "import backend.app, worker.service.ray"
USER hddrl
ENV HDDRL_DATA_DIR=/data
EXPOSE 8000
CMD ["hddrl", "serve", "--host", "0.0.0.0", "--port", "8000"]
