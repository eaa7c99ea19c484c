// report.html: the views of a matrix, a tune or a calibration, drawn from the JSON in #agv-data with the
// embedded plotly.js. Nothing here fetches anything: the page works offline, opened from disk. The page holds
// these files as one script, in the order of `SCRIPT` in matrix/src/report/page.rs, start.js last.
"use strict";

const DATA = JSON.parse(document.getElementById("agv-data").textContent);
const PLOT_CONFIG = { displaylogo: false, responsive: true };
const PASS_RATE = "pass_rate";

// ---- small helpers -------------------------------------------------------------------------------------

function el(tag, attrs, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "class") node.className = v;
    else if (k.startsWith("on")) node.addEventListener(k.slice(2), v);
    else node.setAttribute(k, v);
  }
  for (const c of children.flat()) node.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return node;
}

/// A table of one header row `head` (th cells) and `rows` (each a list of td cells).
function headedTable(attrs, head, rows) {
  const body = rows.map((cells) => el("tr", {}, ...cells));
  return el("table", attrs, el("thead", {}, el("tr", {}, ...head)), el("tbody", {}, body));
}

function number(v) {
  if (v === null || v === undefined || v === "") return "";
  if (typeof v !== "number") return String(v);
  if (!isFinite(v)) return String(v);
  if (v === 0) return "0";
  const a = Math.abs(v);
  return a >= 1e-3 && a < 1e5 ? String(Number(v.toPrecision(4))) : v.toExponential(3);
}

/// A value as cases.csv writes it: the number it reads as, else the text ("" stays "").
function numberOrText(text) {
  const v = Number(text);
  return text !== "" && isFinite(v) ? v : text;
}

function percent(share) {
  return (100 * share).toFixed(1) + " %";
}

function select(id, options, value, onchange) {
  const s = el("select", { id });
  for (const [v, label] of options) s.append(el("option", { value: v }, label));
  if (value !== undefined) s.value = value;
  s.addEventListener("change", () => onchange(s.value));
  return s;
}

function section(id, title, ...children) {
  document.getElementById("nav").append(el("a", { href: "#" + id }, title));
  return el("section", { id }, el("h2", {}, title), ...children);
}

function keyValueTable(rows) {
  return el(
    "table",
    {},
    el(
      "tbody",
      {},
      rows.map(([k, v]) => el("tr", {}, el("th", {}, k), el("td", {}, v))),
    ),
  );
}
