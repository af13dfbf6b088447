// A study: the objective over the grid (feasible and infeasible, the best starred, the
// refined point a diamond; a click shows a variant's figures), and its baseline, best and
// refined side by side on one colour scale, animated together.
import { api } from "./api.js";
import { colourOf, drawColourBar } from "./colours.js";
import { label, titled } from "./labels.js";
import { CyclePlot } from "./plot.js";

function metricOf(result) {
  const o = result.objective;
  return o ? o.minimise || o.maximise : "peak_pressure_mpa";
}

function figure(variant, name) {
  const value = variant.summary[name] ?? variant.indices[name];
  return value === undefined ? null : value;
}

// Where a value falls among an axis's (increasing) values, in cells: 0 at the first, 1 at
// the second, fractions between (the refined point lies between grid points).
function fractionalIndex(values, value) {
  if (values.length < 2) return 0;
  for (let i = 0; i < values.length - 1; i += 1) {
    if (value <= values[i + 1]) return i + (value - values[i]) / (values[i + 1] - values[i]);
  }
  return values.length - 1;
}

// ``held``: the values of the axes beyond the first two that the grid shows a slice at.
function drawGrid(canvas, result, selected, held) {
  const g = canvas.getContext("2d");
  const { width, height } = canvas;
  g.clearRect(0, 0, width, height);
  const metric = metricOf(result);
  const axes = result.axes;
  const xs = axes[0].values;
  const ys = axes.length > 1 ? axes[1].values : [0];
  const shown = result.variants
    .map((v, k) => ({ v, k }))
    .filter(({ v }) => v.values.slice(2).every((x, i) => x === held[i + 2]));
  const values = shown.map(({ v }) => figure(v, metric)).filter((x) => x !== null);
  const lo = Math.min(...values);
  const hi = Math.max(...values, lo + 1e-12);
  const left = 80;
  const top = 20;
  const cw = (width - left - 20) / xs.length;
  const ch = (height - top - 50) / ys.length;
  const cells = [];
  for (const { v, k } of shown) {
    const i = xs.indexOf(v.values[0]);
    const j = axes.length > 1 ? ys.indexOf(v.values[1]) : 0;
    const x = left + i * cw;
    const y = top + (ys.length - 1 - j) * ch;
    const value = figure(v, metric);
    const [r, gr, b] = value === null ? [200, 200, 200] : colourOf(((value - lo) / (hi - lo)) * 0.9 + 0.05, 1);
    g.fillStyle = `rgb(${r},${gr},${b})`;
    g.fillRect(x, y, cw - 1, ch - 1);
    g.fillStyle = "#000";
    g.font = "11px sans-serif";
    g.fillText(value === null ? "n/a" : value.toPrecision(3), x + 4, y + 14);
    if (!v.feasible) {
      g.strokeStyle = "#fff";
      g.lineWidth = 2;
      g.beginPath();
      g.moveTo(x + cw / 2 - 7, y + ch / 2 - 7);
      g.lineTo(x + cw / 2 + 7, y + ch / 2 + 7);
      g.moveTo(x + cw / 2 + 7, y + ch / 2 - 7);
      g.lineTo(x + cw / 2 - 7, y + ch / 2 + 7);
      g.stroke();
    }
    if (result.best && k === result.best.variant) {
      g.fillStyle = "#ffd700";
      g.font = "22px sans-serif";
      g.fillText("★", x + cw / 2 - 8, y + ch / 2 + 8);
    }
    if (k === selected) {
      g.strokeStyle = "#000";
      g.lineWidth = 3;
      g.strokeRect(x + 1, y + 1, cw - 3, ch - 3);
    }
    cells.push({ k, x, y, w: cw, h: ch });
  }
  // The refinement's point, off the grid, where it improved on the best: a diamond.
  canvas.refined = null;
  const refined = result.refined;
  if (refined && refined.improved) {
    const rx = left + (fractionalIndex(xs, refined.values[0]) + 0.5) * cw;
    const ry = top + (ys.length - 1 - (axes.length > 1 ? fractionalIndex(ys, refined.values[1]) : 0) + 0.5) * ch;
    g.fillStyle = "#fff";
    g.strokeStyle = "#000";
    g.lineWidth = 2;
    g.beginPath();
    g.moveTo(rx, ry - 9);
    g.lineTo(rx + 9, ry);
    g.lineTo(rx, ry + 9);
    g.lineTo(rx - 9, ry);
    g.closePath();
    g.fill();
    g.stroke();
    canvas.refined = { x: rx, y: ry };
  }
  g.fillStyle = "#222";
  g.font = "12px sans-serif";
  xs.forEach((x, i) => g.fillText(String(x), left + i * cw + cw / 2 - 6, height - 30));
  g.fillText(titled(axes[0].path), left, height - 10);
  if (axes.length > 1) {
    ys.forEach((y, j) => g.fillText(String(y), 34, top + (ys.length - 1 - j) * ch + ch / 2));
    g.save();
    g.translate(12, top + (ys.length * ch) / 2);
    g.rotate(-Math.PI / 2);
    g.textAlign = "center";
    g.fillText(titled(axes[1].path), 0, 0);
    g.restore();
  }
  // The colour legend: the metric from its lowest to its highest value on the grid.
  const legend = width - 280;
  for (let i = 0; i <= 100; i += 1) {
    const [r, gr, b] = colourOf((i / 100) * 0.9 + 0.05, 1);
    g.fillStyle = `rgb(${r},${gr},${b})`;
    g.fillRect(legend + i, height - 22, 1, 10);
  }
  g.fillStyle = "#222";
  g.font = "11px sans-serif";
  g.fillText(lo.toPrecision(3), legend - 34, height - 13);
  g.fillText(`${hi.toPrecision(3)} ${titled(metric)}`, legend + 104, height - 13);
  if (axes.length > 2) {
    const heldText = axes.slice(2).map((a, i) => `${titled(a.path)} = ${held[i + 2]}`).join(", ");
    g.fillText(`a slice at ${heldText}`, left, 12);
  }
  canvas.cells = cells;
  return cells;
}

// The refinement in words: where it went and what it found, or why it found nothing.
function refinedText(result) {
  const r = result.refined;
  if (!r) return "";
  const names = result.axes.map((a) => label(a.path));
  const at = names.map((n, i) => `${n} ${r.values[i].toFixed(1)}`).join(", ");
  return r.improved
    ? `, refined ${r.value.toPrecision(4)} at ${at} (${r.evaluations} solves: ${r.search_message})`
    : `; the refinement found nothing better (${r.evaluations} solves)`;
}

export async function showStudy(app, job, ui) {
  const { element, frameControls, surfacePanel, viewer } = ui;
  const result = await api.result(job.id);
  const metric = metricOf(result);
  const grid = element("canvas", { id: "grid", width: "700", height: "380" });
  const details = element("div", { id: "variant" });
  // The slice of a grid of more than two axes: the best's values, changed by a selector each.
  const held = result.best ? [...result.best.values] : result.axes.map((a) => a.values[0]);
  let selected = result.best ? result.best.variant : 0;
  const slicers = result.axes.slice(2).map((axis, i) => {
    const choice = element("select", { id: `slice-${i + 2}`, "aria-label": titled(axis.path) });
    for (const value of axis.values) choice.append(element("option", { value: String(value), text: String(value) }));
    choice.value = String(held[i + 2]);
    choice.addEventListener("change", () => {
      held[i + 2] = Number(choice.value);
      drawGrid(grid, result, selected, held);
    });
    return element("label", { class: "slice" }, `${titled(axis.path)}: `, choice);
  });
  const select = (k) => {
    selected = k;
    const v = result.variants[k];
    drawGrid(grid, result, k, held);
    const names = result.axes.map((a) => label(a.path));
    details.replaceChildren(
      element("h3", { text: `variant ${k}: ${names.map((n, i) => `${n} = ${v.values[i]}`).join(", ")}` }),
      element("p", { text: `${v.status}, ${v.feasible ? "feasible" : `infeasible: ${v.violations.join("; ")}`}` }),
      element("p", {
        text: `${titled(metric)} ${figure(v, metric)?.toPrecision(4) ?? "n/a"}; peak ${v.summary.peak_pressure_mpa?.toFixed(2) ?? "n/a"} MPa, `
          + `contact ${v.summary.contact_area_mm2?.toFixed(0) ?? "n/a"} mm², lateral CE ${v.indices.lateral_ce_deg?.toFixed(1) ?? "n/a"}°`,
      }),
    );
    details.dataset.variant = String(k);
  };
  grid.addEventListener("click", (event) => {
    const box = grid.getBoundingClientRect();
    const x = ((event.clientX - box.left) * grid.width) / box.width;
    const y = ((event.clientY - box.top) * grid.height) / box.height;
    const cell = (grid.cells || []).find((c) => x >= c.x && x < c.x + c.w && y >= c.y && y < c.y + c.h);
    if (cell) select(cell.k);
  });
  const summary = result.summary;
  const head = [
    element("p", { class: "back" }, element("a", { href: "./", text: "← jobs" })),
    element("h1", { text: `Study ${job.id.slice(0, 12)}` }),
    ...(slicers.length ? [element("p", { id: "slicers" }, ...slicers)] : []),
    element("p", {
      id: "study-figures",
      text: `${summary.variants} variants, ${summary.feasible} feasible; ${titled(metric)}: baseline ${summary.baseline_value?.toPrecision(4) ?? "n/a"}, best ${summary.best_value?.toPrecision(4) ?? "n/a"}${refinedText(result)}`,
    }),
  ];
  const members = [["baseline", "baseline"]];
  if (result.best_result) members.push(["best", "best"]);
  if (result.refined_result) members.push(["refined", "refined"]);
  const frames = await Promise.all(members.map(([variant]) => api.frames(job.id, variant)));
  const vmax = Math.max(...frames.map((f) => f.header.pressure_max_mpa || 0), 1e-12);
  const panels = frames.map((f, i) => surfacePanel(f, members[i][1]));
  const header = frames[0].header;
  let views = [];
  let plots = [];
  const plotCanvases = frames.map(() => element("canvas", { class: "cycle", width: "520", height: "180" }));
  const controls = frameControls(header, (k) => {
    views.forEach((v) => v.setFrame(Math.min(k, v.header.labels.length - 1)));
    plots.forEach((p, i) => p.draw(Math.min(k, frames[i].header.labels.length - 1)));
  });
  app.replaceChildren(
    ...head,
    element("div", { class: "layout" }, grid, details),
    element("div", { class: "pair" }, ...panels.map((p, i) => element("div", {}, p.panel, plotCanvases[i]))),
    controls.node,
  );
  views = panels.map((p) => p.mount());
  views.forEach((v) => {
    v.setScale(vmax);
    drawColourBar(v.bar, vmax);
  });
  plots = frames.map((f, i) => new CyclePlot(plotCanvases[i], f.header));
  if (frames.every((f) => f.arrays.head_peak_pressure_mpa)) {
    // the members' femoral heads side by side, on one colour scale (an osteotomy moves a lesion)
    const top = Math.max(...frames.map((f) => ui.largest(f.arrays.head_peak_pressure_mpa)));
    const heads = frames.map((f, i) => ui.headPanel(f, `${members[i][1]}: the femoral head, from above`, top));
    app.append(element("div", { class: "pair" }, ...heads.map((h) => h.panel)));
    heads.forEach((h) => h.mount());
  }
  select(result.best ? result.best.variant : 0);
  controls.go(Math.max(0, header.labels.indexOf(header.summary.peak_case)));
  viewer.study = { result, select };
}
