// Pressure -> colour, exactly as the PNG maps (matplotlib's turbo, no contact grey).
import { NO_CONTACT, TURBO } from "./turbo.js";

export function colourOf(pressure, vmax) {
  if (!(pressure > 0) || !Number.isFinite(pressure)) return NO_CONTACT;
  const k = Math.max(0, Math.min(255, Math.round((pressure / vmax) * 255)));
  return [TURBO[3 * k], TURBO[3 * k + 1], TURBO[3 * k + 2]];
}

// A vertical colour bar in MPa on a canvas: 0 at the bottom, vmax at the top.
export function drawColourBar(canvas, vmax) {
  const g = canvas.getContext("2d");
  const { width, height } = canvas;
  g.clearRect(0, 0, width, height);
  const top = 26;
  const bottom = height - 40;
  for (let y = top; y <= bottom; y += 1) {
    const [r, gr, b] = colourOf(((bottom - y) / (bottom - top)) * vmax || 1e-12, vmax);
    g.fillStyle = `rgb(${r},${gr},${b})`;
    g.fillRect(0, y, 22, 1);
  }
  g.fillStyle = `rgb(${NO_CONTACT.join(",")})`;
  g.fillRect(0, height - 24, 22, 14);
  g.fillStyle = "#222";
  g.font = "12px sans-serif";
  for (let i = 0; i <= 4; i += 1) {
    const y = bottom - (i / 4) * (bottom - top);
    g.fillText(`${((i / 4) * vmax).toFixed(2)}`, 28, y + 4);
  }
  g.fillText("MPa", 28, 12);
  g.fillText("no contact", 28, height - 13);
  canvas.dataset.top = String(top);
  canvas.dataset.bottom = String(bottom);
}
