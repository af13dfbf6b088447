// Pressure -> colour, exactly as the PNG maps (matplotlib's turbo, no contact grey).
import { NO_CONTACT, TURBO } from "./turbo.js";

export function colourOf(pressure, vmax) {
  if (!(pressure > 0) || !Number.isFinite(pressure)) return NO_CONTACT;
  const k = Math.max(0, Math.min(255, Math.round((pressure / vmax) * 255)));
  return [TURBO[3 * k], TURBO[3 * k + 1], TURBO[3 * k + 2]];
}

// A vertical colour bar in MPa on a canvas: 0 at the bottom, vmax at the top.
export function drawColourBar(canvas, vmax) {
  drawBar(canvas, 0, vmax, (v) => colourOf(v || 1e-12, vmax), "no contact", NO_CONTACT);
}

// A bar from low (bottom) to high (top) in colours colour(value), with five ticks, and a
// footer (a swatch of footerColour, when given, beside it).
function drawBar(canvas, low, high, colour, footer, footerColour) {
  const g = canvas.getContext("2d");
  const { width, height } = canvas;
  g.clearRect(0, 0, width, height);
  const top = 26;
  const bottom = height - 40;
  for (let y = top; y <= bottom; y += 1) {
    const [r, gr, b] = colour(low + ((bottom - y) / (bottom - top)) * (high - low));
    g.fillStyle = `rgb(${r},${gr},${b})`;
    g.fillRect(0, y, 22, 1);
  }
  if (footerColour) {
    g.fillStyle = `rgb(${footerColour.join(",")})`;
    g.fillRect(0, height - 24, 22, 14);
  }
  g.fillStyle = "#222";
  g.font = "12px sans-serif";
  for (let i = 0; i <= 4; i += 1) {
    const y = bottom - (i / 4) * (bottom - top);
    g.fillText(`${(low + (i / 4) * (high - low)).toFixed(2)}`, 28, y + 4);
  }
  g.fillText("MPa", 28, 12);
  g.fillText(footer, 28, height - 13);
  canvas.dataset.top = String(top);
  canvas.dataset.bottom = String(bottom);
}

// A difference (MPa) -> colour on a blue-white-red scale symmetric about 0 (matplotlib's
// RdBu_r ends, as the PNG's difference map): blue where the first is lower, red higher.
const BLUE = [5, 48, 97];
const WHITE = [247, 247, 247];
const RED = [103, 0, 31];

export function differenceColourOf(value, span) {
  if (!Number.isFinite(value)) return NO_CONTACT;
  const t = Math.max(-1, Math.min(1, value / span));
  const end = t < 0 ? BLUE : RED;
  const w = Math.abs(t);
  return WHITE.map((c, i) => Math.round(c + (end[i] - c) * w));
}

// The difference's bar: -span at the bottom, +span at the top.
export function drawDifferenceBar(canvas, span) {
  drawBar(canvas, -span, span, (v) => differenceColourOf(v, span), "DEA − FE");
}
