// Names for the generated schema types (src/api/schema.d.ts is generated: never edit it).
import type { components } from "./schema";

type S = components["schemas"];
export type RunPublic = S["RunPublic"];
export type RunCreate = S["RunCreate"];
export type StudyCreate = S["StudyCreate"];
export type StudyPublic = S["StudyPublic"];
export type JobState = S["JobState"];
export type JobPublic = S["JobPublic"];
export type Series = S["Series"];
export type EvaluationPublic = S["EvaluationPublic"];
export type EvaluationCreate = S["EvaluationCreate"];
export type ArtifactPublic = S["ArtifactPublic"];
export type CompareResponse = S["CompareResponse"];
export type CompareRow = S["CompareRow"];
export type ReproductionResponse = S["ReproductionResponse"];
export type Finding = S["Finding"];
export type Curve = S["Curve"];
export type TerrainStats = S["TerrainStats"];
export type Interval = S["Interval"];
export type Health = S["Health"];
export type Variant = S["Variant"];
export type EpisodePublic = S["EpisodePublic"];
export type ReplaySummary = S["ReplaySummary"];
export type VideoPublic = S["VideoPublic"];
export type Meta = S["Meta"];
/** Architecture codes and task ids as the schema enumerates them (from the catalogue). */
export type ArchCode = S["RunCreate"]["arch"];
export type TaskId = S["RunCreate"]["task"];
export type FieldMeta = S["FieldMeta"];
export type QueueJob = S["QueueJob"];
export type DeleteReport = S["DeleteReport"];

/** Terminal states: a run in one of them never changes again. */
export const TERMINAL: ReadonlySet<JobState> = new Set(["succeeded", "failed", "cancelled"]);
