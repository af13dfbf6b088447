// A cohort: each statistic the request named (n, mean ± sd, median, 5–95 %, range) and
// every member with its status, its peak pressure and lateral CE angle, or why it failed.
import { api } from "./api.js";
import { titled } from "./labels.js";

function number(value, digits = 3) {
  return value === null || value === undefined ? "n/a" : Number(value).toPrecision(digits);
}

function row(element, cells, header = false) {
  return element("tr", {}, ...cells.map((text) => element(header ? "th" : "td", { text: String(text) })));
}

export async function showCohort(app, job, ui) {
  const { element } = ui;
  const result = await api.result(job.id);
  const counts = result.summary;
  const statistics = element(
    "table",
    { id: "cohort-statistics" },
    row(element, ["figure", "n", "mean", "sd", "median", "p5–p95", "min–max"], true),
    ...Object.entries(result.statistics).map(([name, s]) =>
      row(element, [
        titled(name), s.n, number(s.mean), number(s.sd), number(s.median),
        `${number(s.p5)}–${number(s.p95)}`, `${number(s.min)}–${number(s.max)}`,
      ])),
  );
  const members = element(
    "table",
    { id: "cohort-members" },
    row(element, ["member", "status", titled("peak_pressure_mpa"), titled("lateral_ce_deg"), "message"], true),
    ...result.members.map((m) =>
      row(element, [
        m.id, m.status, number(m.summary?.peak_pressure_mpa), number(m.indices?.lateral_ce_deg), m.message ?? "",
      ])),
  );
  for (const [k, m] of result.members.entries()) {
    if (m.status === "failed") members.rows[k + 1].classList.add("failed");
  }
  app.replaceChildren(
    element("p", { class: "back" }, element("a", { href: "./", text: "← jobs" })),
    element("h1", { text: `Cohort ${job.id.slice(0, 12)}` }),
    element("p", {
      id: "cohort-counts",
      text: `${counts.members} members: ${counts.succeeded} succeeded, ${counts.failed} failed`,
    }),
    statistics,
    element("h2", { text: "Members" }),
    members,
  );
}
