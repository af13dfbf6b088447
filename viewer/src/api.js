// The service's API as the viewer calls it: same origin, a key (when the service wants
// one) from sessionStorage only, sent as a Bearer header and never put in a URL.

const KEY = "dea-api-key";

export class NeedsKey extends Error {}

export function storedKey() {
  return sessionStorage.getItem(KEY);
}

export function storeKey(key) {
  sessionStorage.setItem(KEY, key);
}

export function forgetKey() {
  sessionStorage.removeItem(KEY);
}

async function call(path, kind = "json") {
  const headers = {};
  const key = storedKey();
  if (key) headers.Authorization = `Bearer ${key}`;
  const response = await fetch(path, { headers, cache: "no-store" });
  if (response.status === 401 || response.status === 403) {
    forgetKey();
    throw new NeedsKey(response.status === 401 ? "this service needs an API key" : "this key may not read jobs");
  }
  if (!response.ok) {
    let detail = `${response.status} ${response.statusText}`;
    try {
      const problem = await response.json();
      detail = problem.detail || problem.title || detail;
    } catch (_) {
      // not a problem document
    }
    throw new Error(detail);
  }
  return kind === "json" ? response.json() : response.arrayBuffer();
}

export const api = {
  ready: () => fetch("/readyz", { cache: "no-store" }).then((r) => r.json()),
  jobs: (limit = 50) => call(`/v1/jobs?limit=${limit}`),
  job: (id) => call(`/v1/jobs/${encodeURIComponent(id)}`),
  result: (id) => call(`/v1/jobs/${encodeURIComponent(id)}/result`),
  frames: (id, variant) =>
    call(`/v1/jobs/${encodeURIComponent(id)}/result.frames${variant ? `?variant=${variant}` : ""}`, "binary").then(
      readFrames,
    ),
};

// The frames payload (dea_engine/outputs/exports.py): "DEAF", uint32 header length, JSON
// header, padding to 4 bytes, then the arrays at their offsets.
export function readFrames(buffer) {
  const bytes = new Uint8Array(buffer);
  const magic = String.fromCharCode(...bytes.slice(0, 4));
  if (magic !== "DEAF") throw new Error("not a frames payload");
  const length = new DataView(buffer).getUint32(4, true);
  const header = JSON.parse(new TextDecoder().decode(bytes.slice(8, 8 + length)));
  const start = 8 + length + ((4 - ((8 + length) % 4)) % 4);
  const types = { "<f4": Float32Array, "<u4": Uint32Array, "|u1": Uint8Array };
  const arrays = {};
  for (const item of header.arrays) {
    const count = item.shape.reduce((a, b) => a * b, 1);
    arrays[item.name] = new types[item.dtype](buffer, start + item.offset, count);
  }
  return { header, arrays };
}
