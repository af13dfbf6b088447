// The cycle plot: peak pressure (red, MPa, left axis) and contact area (blue, %, right
// axis) against the cycle (or the case number), ticks and units on each axis, with a
// cursor at the current frame.

// Round tick values from 0 to top: steps of 1, 2 or 5 times a power of ten, about n.
export function ticks(top, n = 5) {
  const raw = top / n;
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * power).find((s) => s >= raw);
  const out = [];
  for (let v = 0; v <= top * (1 + 1e-9); v += step) out.push(Number(v.toPrecision(12)));
  return out;
}

export class CyclePlot {
  constructor(canvas, header) {
    this.canvas = canvas;
    this.header = header;
    const pct = header.cycle_percent;
    this.x = pct.every((p) => p !== null) ? pct : pct.map((_, k) => k);
    this.xLabel = pct.every((p) => p !== null) ? "cycle (%)" : "case";
    this.peak = header.peak_pressure_mpa;
    this.area = header.contact_area_percent;
  }

  draw(frame) {
    const g = this.canvas.getContext("2d");
    const { width, height } = this.canvas;
    const left = 48;
    const right = width - 48;
    const top = 14;
    const bottom = height - 30;
    g.clearRect(0, 0, width, height);
    const xmin = Math.min(...this.x);
    const xmax = Math.max(...this.x, xmin + 1);
    const pmax = Math.max(...this.peak.map((p) => p || 0), 1e-12);
    const sx = (x) => left + ((x - xmin) / (xmax - xmin)) * (right - left);
    const line = (values, vmax, colour) => {
      g.strokeStyle = colour;
      g.lineWidth = 2;
      g.beginPath();
      let drawing = false;
      values.forEach((value, k) => {
        if (value === null) {
          drawing = false;
          return;
        }
        const y = bottom - (value / vmax) * (bottom - top);
        if (drawing) g.lineTo(sx(this.x[k]), y);
        else g.moveTo(sx(this.x[k]), y);
        drawing = true;
      });
      g.stroke();
    };
    g.strokeStyle = "#999";
    g.lineWidth = 1;
    g.strokeRect(left, top, right - left, bottom - top);
    line(this.peak, pmax * 1.05, "#d62728");
    line(this.area, 105, "#1f77b4");
    g.fillStyle = "#222";
    g.font = "10px sans-serif";
    const ptop = pmax * 1.05;
    const drawn = { left: [], right: [], bottom: [] };
    g.textAlign = "right";
    for (const v of ticks(ptop, 4)) {
      const y = bottom - (v / ptop) * (bottom - top);
      g.fillRect(left - 4, y, 4, 1);
      g.fillText(String(v), left - 6, y + 3);
      drawn.left.push(v);
    }
    g.textAlign = "left";
    for (const v of ticks(100, 5)) {
      const y = bottom - (v / 105) * (bottom - top);
      g.fillRect(right, y, 4, 1);
      g.fillText(String(v), right + 6, y + 3);
      drawn.right.push(v);
    }
    g.textAlign = "center";
    for (const v of ticks(xmax - xmin, 5)) {
      const x = sx(xmin + v);
      g.fillRect(x, bottom, 1, 4);
      g.fillText(String(xmin + v), x, bottom + 13);
      drawn.bottom.push(xmin + v);
    }
    g.fillText(this.xLabel, (left + right) / 2, height - 2);
    g.save();
    g.translate(10, (top + bottom) / 2);
    g.rotate(-Math.PI / 2);
    g.fillText("MPa", 0, 0);
    g.restore();
    g.save();
    g.translate(width - 4, (top + bottom) / 2);
    g.rotate(-Math.PI / 2);
    g.fillText("%", 0, 0);
    g.restore();
    g.textAlign = "left";
    this.canvas.dataset.ticks = JSON.stringify(drawn);
    g.fillStyle = "#d62728";
    g.fillText("peak pressure (MPa)", left + 6, top + 14);
    g.fillStyle = "#1f77b4";
    g.fillText("contact area (%)", left + 130, top + 14);
    const cursor = sx(this.x[frame]);
    g.strokeStyle = "#000";
    g.lineWidth = 1.5;
    g.beginPath();
    g.moveTo(cursor, top);
    g.lineTo(cursor, bottom);
    g.stroke();
    this.canvas.dataset.cursorX = cursor.toFixed(1);
  }
}
