// Must NOT compile: a misspelt field and an activity that is not a preset
// (tests/test_typescript.py checks that tsc --strict names both).
import type { components } from "./api";

type Schemas = components["schemas"];

export function peak(result: Schemas["HipResult"]): number | null {
  return result.summary.peak_presure_mpa;
}

export const jogging: Schemas["HipLoadsResult"]["activity"] = "jogging";
