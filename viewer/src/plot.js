// The cycle plot: peak pressure (red) and contact area (blue) against the cycle (or the
// case number), with a cursor at the current frame.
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
    g.font = "11px sans-serif";
    g.fillText(`${(pmax * 1.05).toFixed(1)} MPa`, 2, top + 8);
    g.fillText("0", left - 12, bottom);
    g.fillText("105 %", right + 4, top + 8);
    g.fillText(this.xLabel, (left + right) / 2 - 20, height - 8);
    g.fillStyle = "#d62728";
    g.fillText("peak pressure", left + 6, top + 14);
    g.fillStyle = "#1f77b4";
    g.fillText("contact area", left + 100, top + 14);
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
