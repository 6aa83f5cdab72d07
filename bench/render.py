"""Benchmark: video export of a replay, per-frame time and the whole episode's total.

Usage: python bench/render.py [--steps 300] [--robots 1] [--smoothness 0.6] [--baseline-frames 2]

Records a Task-1 episode of ``--steps`` environment steps (random actions, on the terrain
of the given smoothness) with the engine's replay writer, renders it as the worker does
(``worker.render.child.render_in_subprocess``: a child process with offscreen EGL, else OSMesa;
MP4 and GIF), and prints the per-frame time and the total. The baseline, measured in the
same run: MuJoCo's renderer on the env's own model (the whole 800 m x 80 m height field),
a few frames. Goal (not asserted anywhere): a 300-step episode in under 30 s.

The last line printed is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from worker.render.child import RenderRequest, gl_backends, render_in_subprocess
from worker.render.spec import VideoConfig
from worker.run.replay import record_random

_BASELINE = """
import json, sys, time
import mujoco
from worker.sim.envs import AntTaskEnv
env = AntTaskEnv(task=1, smoothness={s})
env.reset(seed=3)
r = mujoco.Renderer(env.model, {h}, {w})
cam = mujoco.MjvCamera(); cam.distance = 4.0; cam.elevation = -28.0
times = []
for k in range({n}):
    cam.lookat[:] = env.data.qpos[:3]
    t = time.perf_counter(); r.update_scene(env.data, cam); r.render()
    times.append(time.perf_counter() - t)
print(json.dumps({{"per_frame_s": min(times)}}))
"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--robots", type=int, default=1, help="replays of one draw in one video")
    parser.add_argument("--smoothness", type=float, default=0.6)
    parser.add_argument("--width", type=int, default=VideoConfig.width)
    parser.add_argument("--height", type=int, default=VideoConfig.height)
    parser.add_argument("--baseline-frames", type=int, default=2)
    args = parser.parse_args()
    backend = gl_backends()[0]
    with tempfile.TemporaryDirectory() as tmp:
        paths = []
        for i in range(args.robots):
            p = Path(tmp) / f"ep{i}.npz"
            # One episode seed (terrain, start, target); the robots differ by their actions.
            record_random(p, args.steps - 10 * i, smoothness=args.smoothness, seed=3,
                          action_seed=i)
            paths.append(str(p))
        t0 = time.perf_counter()
        files = render_in_subprocess(RenderRequest(
            replays=paths, out_dir=str(Path(tmp) / "out"),
            config={"width": args.width, "height": args.height}))
        total = time.perf_counter() - t0
        size = files.mp4.stat().st_size
        gif_size = files.gif.stat().st_size
    baseline = None
    if args.baseline_frames > 0:
        code = _BASELINE.format(s=args.smoothness, w=args.width, h=args.height,
                                n=args.baseline_frames)
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             env={**os.environ, "MUJOCO_GL": backend}, check=True,
                             cwd=str(Path(__file__).resolve().parent.parent))
        baseline = json.loads(out.stdout.strip().splitlines()[-1])["per_frame_s"]
    per_frame = files.timings["render"] / files.frames
    print(f"backend MUJOCO_GL={backend}, {files.frames} frames of {files.width}x{files.height}, "
          f"{args.robots} robot(s)")
    print(f"scene {files.timings['scene']:.2f} s, render {per_frame * 1e3:.1f} ms/frame, encode "
          f"{files.timings['encode']:.2f} s; MP4 {size / 1e6:.2f} MB, GIF {gif_size / 1e6:.2f} MB")
    print(f"total (child process, {args.steps}-step episode): {total:.1f} s (goal: < 30 s)")
    if baseline is not None:
        print(f"baseline, whole height field: {baseline * 1e3:.0f} ms/frame "
              f"(x{baseline / per_frame:.0f} the cropped scene's)")
    print(json.dumps({"backend": backend, "frames": files.frames, "robots": args.robots,
                      "per_frame_render_s": per_frame, "total_s": total,
                      "scene_s": files.timings["scene"], "encode_s": files.timings["encode"],
                      "baseline_per_frame_s": baseline, "mp4_bytes": size,
                      "gif_bytes": gif_size}))


if __name__ == "__main__":
    main()
