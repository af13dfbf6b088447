// Reads the typed result as a front-end would; must compile with tsc --strict against the
// types openapi-typescript generates from openapi/openapi.json (tests/test_typescript.py).
import type { components, paths } from "./api";

type Schemas = components["schemas"];
type HipResult = Schemas["HipResult"];
type HipStudyResult = Schemas["HipStudyResult"];

// Always-present fields are required: no `undefined` in their types.
export function peak(result: HipResult): number | null {
  const value: number | null = result.summary.peak_pressure_mpa;
  return value;
}

export function coverage(result: HipResult): [number | null, number | null] {
  const indices: Schemas["CoverageIndices"] = result.geometry.indices;
  return [indices.lateral_ce_deg, indices.internal_rotation_90_flexion_deg];
}

export function warnings(result: HipResult): string[] {
  return [...result.summary.warnings, ...result.cases.flatMap((c) => c.warnings)];
}

export function lesionRatio(result: HipResult): number | null {
  return result.lesion === null ? null : result.lesion.intact_ratio_percent;
}

export function refined(study: HipStudyResult): number | null {
  return study.refined === null ? null : study.refined.value;
}

// Activities are typed: a name is one of the presets.
export const walking: Schemas["HipLoadsResult"]["activity"] = "normal_walking";
export function activityNames(list: Schemas["Activity"][]): string[] {
  return list.map((a) => a.name);
}

// The result route answers the result or its summary view.
type Answer = paths["/v1/jobs/{job_id}/result"]["get"]["responses"][200]["content"]["application/json"];
export function analysisOf(answer: Answer): string {
  return answer.analysis;
}

// A share link, as the API makes it.
export function shareLink(share: Schemas["ShareOut"]): string {
  return share.viewer_url;
}
