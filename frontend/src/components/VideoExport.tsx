// "Export video": a worker renders replays offscreen (MP4 and a GIF preview); the panel
// shows the frames rendered so far, then the download links and the preview. One replay,
// or several of one draw side by side (each robot in its colour).
import { useEffect, useState } from "react";
import { api, unwrap, type ApiError } from "../api/client";
import { useApi } from "../api/hooks";
import type { ReplaySummary, VideoPublic } from "../api/types";
import { useAuth } from "../auth";
import { terrainLabel } from "../lib/archs";
import { fixed } from "../lib/format";
import { videoActive, videoStatusText } from "../lib/video";
import { EmptyState, Spinner } from "./ui";
import { ErrorBanner } from "./ErrorBanner";

function VideoState({ video, onRetry }: { video: VideoPublic; onRetry: () => void }) {
  const frac = video.progress ?? 0;
  return (
    <div className="video-state stack" data-testid={`video-${video.id}`} data-status={video.status}>
      {videoActive(video) && (
        <div className="progress" title={videoStatusText(video)}>
          <div className={`progress-bar progress-${video.status}`} style={{ width: `${(frac * 100).toFixed(1)}%` }} />
          <span className="progress-text">{videoStatusText(video)}</span>
        </div>
      )}
      {video.status === "failed" && (
        <div className="banner banner-error row gap" role="alert">
          <span>{videoStatusText(video)}</span>
          <button type="button" onClick={onRetry}>Try again</button>
        </div>
      )}
      {video.video_url && (
        <div className="row gap">
          {video.gif_url && <img className="video-preview" src={video.gif_url} alt={`Preview of video ${video.id}`} loading="lazy" />}
          <div className="stack">
            <a className="button" href={video.video_url} download={`video-${video.id}.mp4`}>Download MP4</a>
            {video.gif_url && <a href={video.gif_url} download={`video-${video.id}.gif`}>Download GIF</a>}
            <span className="muted small">{videoStatusText(video)}</span>
          </div>
        </div>
      )}
    </div>
  );
}

/** The export button of one replay (or of several of one draw), and its video once asked for. */
export function VideoExport({ replayIds = [], watchId, initial, colors, label = "Export video" }: {
  /** The replays to draw (one, or several of one draw)... */
  replayIds?: readonly number[];
  /** ...or a side-by-side watch: its robots in its colours. */
  watchId?: number;
  initial?: VideoPublic | null; colors?: readonly string[]; label?: string;
}) {
  const { withToken } = useAuth();
  const [video, setVideo] = useState<VideoPublic | null>(initial ?? null);
  const [error, setError] = useState<string | null>(null);
  const [busy, setBusy] = useState(false);
  const polled = useApi(video && videoActive(video) ? `video:${video.id}` : null,
    () => unwrap(api.GET("/api/videos/{video_id}", { params: { path: { video_id: video?.id ?? 0 } } })), 1000);
  const latest = polled.data && polled.data.id === video?.id ? polled.data : null;
  const shown = latest ?? video;
  useEffect(() => {
    if (latest && !videoActive(latest)) setVideo(latest); // done or failed: stop polling
  }, [latest]);

  const ask = async () => {
    setBusy(true);
    setError(null);
    try {
      const body = colors ? { colors: [...colors] } : undefined;
      const v = await withToken(() => watchId != null
        ? unwrap(api.POST("/api/watch/{watch_id}/video", { params: { path: { watch_id: watchId } }, body }))
        : replayIds.length === 1
        ? unwrap(api.POST("/api/replays/{replay_id}/video", { params: { path: { replay_id: replayIds[0] ?? 0 } }, body }))
        : unwrap(api.POST("/api/videos", { body: { replay_ids: [...replayIds], ...body } })));
      setVideo(v);
    } catch (exc) {
      setError((exc as ApiError).message);
    }
    setBusy(false);
  };

  return (
    <div className="video-export stack">
      {(!shown || shown.status === "cancelled") && (
        <div><button type="button" disabled={busy} onClick={() => void ask()}>{busy ? "Asking…" : label}</button></div>
      )}
      {error && <div className="banner banner-error" role="alert">{error}</div>}
      {shown && <VideoState video={shown} onRetry={() => void ask()} />}
    </div>
  );
}

function outcome(r: ReplaySummary): string {
  if (r.success) return `success in ${r.length ?? "?"} steps`;
  if (r.fell) return `fell at step ${r.length ?? "?"}`;
  if (r.success === false) return `time limit (${r.length ?? "?"} steps)`;
  return "–";
}

const SHOWN = 12;

/** A run's replays (an evaluation's, or the live ones), each with its video export. */
export function ReplayVideos({ runId, evaluationId }: { runId: number; evaluationId?: number }) {
  const [all, setAll] = useState(false);
  const source = evaluationId != null ? "evaluation" : "live";
  const list = useApi(`replays:${runId}:${evaluationId ?? "live"}`, () => unwrap(api.GET("/api/runs/{run_id}/replays", {
    params: { path: { run_id: runId }, query: { source, evaluation: evaluationId } },
  })));
  if (list.loading) return <Spinner label="Loading replays" />;
  if (list.error && !list.data) return <ErrorBanner error={list.error} onRetry={list.reload} />;
  const items = list.data ?? [];
  if (items.length === 0) {
    return <EmptyState title="No replays to export">{evaluationId != null ? "This evaluation stored no episodes." : "The run has no live episodes yet."}</EmptyState>;
  }
  return (
    <div className="card" data-testid="replay-videos">
      <div className="card-head">
        <h2>Videos <span className="muted small">MP4 and a GIF preview of an episode, rendered by a worker</span></h2>
      </div>
      <table className="data-table">
        <thead><tr><th>Episode</th><th>Terrain</th><th>Outcome</th><th className="num">Return</th><th>Video</th></tr></thead>
        <tbody>
          {(all ? items : items.slice(0, SHOWN)).map((r) => (
            <tr key={r.id} data-testid={`replay-${r.id}`}>
              <td>{r.source === "live" ? `live ${r.name.replace(/^live\/|\.npz$/g, "")}` : `#${r.episode ?? "?"}`}</td>
              <td>{r.smoothness != null ? terrainLabel(r.smoothness.toFixed(1)) : "–"}</td>
              <td>{outcome(r)}</td>
              <td className="num">{fixed(r.return, 2)}</td>
              <td><VideoExport replayIds={[r.id]} initial={r.video} /></td>
            </tr>
          ))}
        </tbody>
      </table>
      {!all && items.length > SHOWN && <button type="button" onClick={() => setAll(true)}>Show all {items.length} episodes</button>}
    </div>
  );
}
