// The service's API as the viewer calls it: same origin, a key (when the service wants
// one) from sessionStorage only, sent as a Bearer header and never put in a URL. A share
// link (/viewer/?job=ID#share=TOKEN) brings its token in the fragment, which no request
// carries: it is kept in memory only, sent the same way, and never asks for a key.

const KEY = "dea-api-key";

export class NeedsKey extends Error {}

// A share link's refusal: expired, revoked, or not this job's; no key would help.
export class ShareRefused extends Error {}

export const shareToken = new URLSearchParams(window.location.hash.slice(1)).get("share");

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
  const key = shareToken || storedKey();
  if (key) headers.Authorization = `Bearer ${key}`;
  const response = await fetch(path, { headers, cache: "no-store" });
  if (shareToken && (response.status === 401 || response.status === 403)) {
    throw new ShareRefused(
      response.status === 401
        ? "this share link has expired or was revoked: ask whoever shared it for a new one"
        : "this share link reads another job",
    );
  }
  if (response.status === 401 || response.status === 403) {
    forgetKey();
    let reason = "this service needs an API key";
    if (response.status === 403) reason = "this key may not read jobs";
    else if (key) reason = "the key was refused (unknown or revoked)";
    throw new NeedsKey(reason);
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
  share: () => call("/v1/share"),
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
