// The viewer: /viewer/ lists the client's jobs, /viewer/?job=ID shows one job or study.
import { NeedsKey, api, shareToken, storeKey, storedKey } from "./api.js";
import { drawColourBar, drawDifferenceBar } from "./colours.js";
import { caseLabel, label as labelOf } from "./labels.js";
import { CyclePlot } from "./plot.js";
import { HeadView, SurfaceView } from "./surface.js";
import { showCohort } from "./cohort.js";
import { showStudy } from "./study.js";

const app = document.getElementById("app");
const viewer = (window.deaViewer = { ready: false, views: [] });

function element(tag, attributes = {}, ...children) {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (name === "text") node.textContent = value;
    else node.setAttribute(name, value);
  }
  for (const child of children) node.append(child);
  return node;
}

function fixed(value, digits = 2, unit = "") {
  return value === null || value === undefined ? "n/a" : `${Number(value).toFixed(digits)}${unit}`;
}

async function askForKey(reason) {
  app.replaceChildren();
  const input = element("input", { type: "password", id: "key", autocomplete: "off", "aria-label": "API key" });
  const form = element(
    "form",
    { id: "key-form" },
    element("p", { text: `${reason}: enter an API key (kept for this tab only).` }),
    input,
    element("button", { type: "submit", text: "Use key" }),
  );
  app.append(form);
  input.focus();
  await new Promise((resolve) =>
    form.addEventListener("submit", (event) => {
      event.preventDefault();
      storeKey(input.value.trim());
      resolve();
    }),
  );
}

async function withKey(work) {
  for (;;) {
    try {
      return await work();
    } catch (error) {
      if (!(error instanceof NeedsKey)) throw error;
      await askForKey(error.message);
    }
  }
}

async function showList() {
  const listing = await api.jobs(100);
  const rows = listing.items.map((job) =>
    element(
      "tr",
      { "data-job": job.id },
      element("td", {}, element("a", { href: `?job=${job.id}`, text: job.id.slice(0, 12) })),
      element("td", { text: job.analysis }),
      element("td", { class: `status ${job.status}`, text: job.status }),
      element("td", { text: `${job.progress.done} / ${job.progress.total}` }),
      element("td", { text: job.created_at.replace("T", " ").slice(0, 19) }),
      element("td", { text: job.patient_ref || "" }),
    ),
  );
  const head = element(
    "tr",
    {},
    ...["job", "analysis", "status", "progress", "created (UTC)", "patient ref"].map((t) => element("th", { text: t })),
  );
  app.replaceChildren(
    element("h1", { text: "Jobs" }),
    rows.length ? element("table", { id: "jobs" }, head, ...rows) : element("p", { text: "No jobs yet." }),
  );
}

// The frame controls: play/pause, a slider, the frame label; they drive every view.
export function frameControls(header, onFrame) {
  const count = header.labels.length;
  const slider = element("input", { type: "range", id: "frame", min: "0", max: String(count - 1), value: "0" });
  const play = element("button", { id: "play", type: "button", text: "Play" });
  const label = element("span", { id: "frame-label" });
  let timer = null;
  const go = (k) => {
    slider.value = String(k);
    label.textContent = `${caseLabel(header.labels[k])} (frame ${k + 1} of ${count})`;
    onFrame(k);
  };
  slider.addEventListener("input", () => go(Number(slider.value)));
  play.addEventListener("click", () => {
    if (timer) {
      clearInterval(timer);
      timer = null;
      play.textContent = "Play";
      return;
    }
    play.textContent = "Pause";
    timer = setInterval(() => go((Number(slider.value) + 1) % count), 1000 / 30);
  });
  return { node: element("div", { class: "controls" }, play, slider, label), go };
}

function facts(header, patientRef) {
  const s = header.summary;
  const g = header.geometry;
  const l = header.loads;
  const i = g.indices || {};
  const rows = [
    ["side", g.side],
    ["activity", l.activity ? labelOf(l.activity) : "explicit cases"],
    ["body weight", l.body_weight_n ? `${l.body_weight_n} N` : "n/a"],
    ["patient ref", patientRef || "none"],
    ["peak pressure", `${fixed(s.peak_pressure_mpa)} MPa (${s.peak_region ? labelOf(s.peak_region) : "n/a"}, ${s.peak_case ? caseLabel(s.peak_case) : "n/a"})`],
    ["mean pressure", `${fixed(s.mean_pressure_mpa)} MPa`],
    ["contact area", `${fixed(s.contact_area_mm2, 0)} mm² (${fixed(s.contact_area_percent, 1)} %)`],
    ["peak exposure", `${fixed(s.peak_exposure_mpa_s, 3)} MPa·s`],
    ["lateral CE", fixed(i.lateral_ce_deg, 1, "°")],
    ["anterior / posterior coverage", `${fixed(i.anterior_coverage_deg, 1, "°")} / ${fixed(i.posterior_coverage_deg, 1, "°")}`],
    ["AASA / PASA", `${fixed(i.anterior_sector_deg, 1, "°")} / ${fixed(i.posterior_sector_deg, 1, "°")}`],
    ["inclination / anteversion", `${fixed(i.inclination_deg, 1, "°")} / ${fixed(i.anteversion_deg, 1, "°")}`],
    ["head coverage", fixed(i.head_coverage_percent, 1, " %")],
    ["flexion / extension", `${fixed(i.flexion_deg, 1, "°")} / ${fixed(i.extension_deg, 1, "°")}`],
    ["abduction / adduction", `${fixed(i.abduction_deg, 1, "°")} / ${fixed(i.adduction_deg, 1, "°")}`],
    ["IR at 90° flexion / ER", `${fixed(i.internal_rotation_90_flexion_deg, 1, "°")} / ${fixed(i.external_rotation_deg, 1, "°")}`],
    ["frames impinging", s.impinging_frames === undefined ? "n/a" : `${s.impinging_frames} of ${s.cases}`],
    ["cases converged", `${s.cases_converged} of ${s.cases}`],
  ];
  if (s.intact_ratio_percent !== null && s.intact_ratio_percent !== undefined) {
    rows.push(["lesion peak / exposure", `${fixed(s.lesion_peak_pressure_mpa)} MPa / ${fixed(s.lesion_exposure_mpa_s, 3)} MPa·s`]);
    rows.push(["intact ratio", fixed(s.intact_ratio_percent, 1, " %")]);
  }
  return element("dl", { class: "facts" }, ...rows.flatMap(([k, v]) => [element("dt", { text: k }), element("dd", { text: v })]));
}

// A surface with its colour bar, in a panel; returns the view.
export function surfacePanel(frames, title, mode = "pressure") {
  const stage = element("div", { class: "stage" });
  const bar = element("canvas", { class: "colour-bar", width: "110", height: "360" });
  const head = element("input", { type: "checkbox" }); // the head's wireframe: off by default
  const panel = element(
    "section",
    { class: "panel" },
    element("h2", { text: title }),
    element("div", { class: "surface-row" }, stage, bar),
    element("label", { class: "toggle" }, head, " femoral head"),
  );
  return { panel, stage, bar, head, mount: () => {
    const view = new SurfaceView(stage, frames, mode);
    head.addEventListener("change", () => view.showHead(head.checked));
    (mode === "difference" ? drawDifferenceBar : drawColourBar)(bar, view.vmax);
    view.bar = bar;
    viewer.views.push(view);
    return view;
  } };
}

async function showJob(id) {
  const job = await api.job(id);
  if (job.status !== "succeeded") {
    app.replaceChildren(
      element("p", { class: "back" }, element("a", { href: "./", text: "← jobs" })),
      element("h1", { text: `Job ${id.slice(0, 12)}` }),
      element("p", { id: "not-ready", text: `${job.status}: ${job.progress.done} of ${job.progress.total} done` }),
    );
    if (job.status === "queued" || job.status === "running") setTimeout(() => showJob(id), 1000);
    viewer.ready = true;
    return;
  }
  if (job.analysis === "hip_study") {
    await showStudy(app, job, { element, frameControls, surfacePanel, headPanel, largest, facts, viewer });
    return;
  }
  if (job.analysis === "hip_cohort") {
    await showCohort(app, job, { element });
    return;
  }
  const frames = await api.frames(id);
  const { header } = frames;
  const surface = surfacePanel(frames, `${header.geometry.side} hip, ${header.loads.activity ? labelOf(header.loads.activity) : "cases"}`);
  const plot = element("canvas", { id: "cycle", width: "640", height: "220" });
  let view = null;
  let cycle = null;
  const controls = frameControls(header, (k) => {
    view?.setFrame(k);
    cycle?.draw(k);
  });
  app.replaceChildren(
    element("p", { class: "back" }, element("a", { href: "./", text: "← jobs" })),
    element("h1", { text: `Job ${id.slice(0, 12)}` }),
    element("div", { class: "layout" }, element("div", {}, surface.panel, controls.node, plot), facts(header, job.patient_ref)),
  );
  view = surface.mount();
  cycle = new CyclePlot(plot, header);
  if (header.cross_check) twinPanels(frames, view);
  if (frames.arrays.head_peak_pressure_mpa) {
    const peaks = frames.arrays.head_peak_pressure_mpa;
    const head = headPanel(frames, "The femoral head, seen from above (anterior up): its peak over the cases", largest(peaks));
    head.panel.id = "femoral-head";
    app.append(head.panel);
    head.mount();
  }
  const peakFrame = Math.max(0, header.labels.indexOf(header.summary.peak_case));
  controls.go(peakFrame);
}

// The finite-element twin beside the DEA: its map on the DEA's colour scale (the larger
// of the two peaks), the difference DEA − FE, and the figures.
function twinPanels(frames, dea) {
  const { header, arrays } = frames;
  const twin = header.cross_check;
  const n = arrays.faces.length / 3;
  const fe = arrays.fe_pressure_mpa;
  const atCase = arrays.pressure_mpa.subarray(twin.frame * n, (twin.frame + 1) * n);
  const difference = new Float32Array(n);
  let span = 1e-12;
  for (let e = 0; e < n; e += 1) {
    const both = atCase[e] > 0 || fe[e] > 0;
    difference[e] = both ? atCase[e] - fe[e] : NaN;
    if (both) span = Math.max(span, Math.abs(difference[e]));
  }
  const vmax = Math.max(header.pressure_max_mpa || 0, twin.peak_pressure_mpa, 1e-12);
  const single = (pressure, location, max) => ({
    header: { ...header, labels: [twin.case], peak_location_mm: [location], pressure_max_mpa: max },
    arrays: { ...arrays, pressure_mpa: pressure },
  });
  const fePanel = surfacePanel(single(fe, twin.peak_location_mm, vmax), `finite elements, ${caseLabel(twin.case)}`);
  const differencePanel = surfacePanel(single(difference, null, span), "DEA − FE", "difference");
  const moved = twin.peak_change_percent === null ? "" : `; its last refinement moved its peak ${fixed(twin.peak_change_percent, 1, " %")}`;
  const figures = element("p", {
    id: "twin-figures",
    text:
      `FE peak ${fixed(twin.peak_pressure_mpa, 2, " MPa")}, contact ${fixed(twin.contact_area_percent, 1, " %")}. ` +
      `DEA − FE: peak ${fixed(twin.peak_difference_percent, 1, " %")}, area ${fixed(twin.area_difference_percent, 1, " %")} ` +
      `(${twin.dofs} unknowns${moved}).`,
  });
  app.append(element("section", { class: "twin" }, element("h2", { text: "The continuum twin" }), figures,
    element("div", { class: "twin-row" }, fePanel.panel, differencePanel.panel)));
  const feView = fePanel.mount();
  const differenceView = differencePanel.mount();
  feView.setFrame(0);
  differenceView.setFrame(0);
  dea.setScale(vmax); // one colour scale for the DEA and the FE
  drawColourBar(dea.bar, vmax);
}

// The largest of an array's values (at least a tiny positive one: a colour scale's top).
function largest(values) {
  let top = 1e-12;
  for (const v of values) if (v > top) top = v;
  return top;
}

// The femoral head's map in a panel, on a colour bar from 0 to vmax; returns the panel and
// how to draw it once it is in the page.
export function headPanel(frames, title, vmax) {
  const stage = element("div", { class: "stage" });
  const bar = element("canvas", { class: "colour-bar", width: "110", height: "360" });
  const panel = element("section", { class: "panel femoral-head" }, element("h2", { text: title }),
    element("div", { class: "surface-row" }, stage, bar));
  return { panel, mount: () => {
    const view = new HeadView(stage, frames, vmax);
    drawColourBar(bar, vmax);
    view.bar = bar;
    viewer.views.push(view);
    return view;
  } };
}

// A share link's banner: read-only, who shared it, until when (UTC); the header's link to
// the job list (which a share cannot read) points at the shared job instead.
async function showShare(id) {
  const share = await api.share();
  const until = share.expires_at.replace("T", " ").slice(0, 16);
  document.querySelector("header a")?.setAttribute("href", `?job=${encodeURIComponent(id)}`);
  document.body.classList.add("shared-mode"); // no "← jobs": a share reads one job
  return element("p", { id: "shared", class: "shared", text: `Shared read-only by ${share.shared_by}, until ${until} UTC.` });
}

async function main() {
  const id = new URLSearchParams(window.location.search).get("job");
  try {
    if (shareToken) {
      if (!id) throw new Error("a share link names its job: /viewer/?job=ID#share=TOKEN");
      const banner = await showShare(id);
      await showJob(id);
      app.prepend(banner);
    } else {
      const ready = await api.ready().catch(() => ({ auth: "keys" }));
      if (ready.auth === "keys" && !storedKey()) await askForKey("this service needs an API key");
      await withKey(() => (id ? showJob(id) : showList()));
    }
  } catch (error) {
    app.replaceChildren(element("p", { class: "error", id: "error", text: String(error.message || error) }));
  }
  viewer.ready = true;
  document.body.dataset.ready = "1";
}

main();
