// ConsolePageHtml (console_page.h).
#include "console_page.h"

namespace crewsim::apps {

const char* ConsolePageHtml() {
  return R"HTML(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>crewsim coach console</title>
<meta name="viewport" content="width=device-width, initial-scale=1">
<style>
 body { font-family: sans-serif; margin: 16px; color: #222; }
 h1 { font-size: 20px; margin: 0 0 4px 0; }
 #meta { color: #666; font-size: 13px; margin-bottom: 10px; }
 table { border-collapse: collapse; margin: 8px 0 16px 0; font-size: 13px; }
 th, td { border-bottom: 1px solid #ddd; padding: 3px 10px; text-align: right; }
 th:first-child, td:first-child { text-align: left; }
 .silent, .absent { color: #c00; font-weight: bold; }
 .bar { display: inline-block; height: 9px; background: #1f77b4; vertical-align: middle; }
 h2 { font-size: 15px; margin: 14px 0 4px 0; }
</style></head>
<body>
<h1 id="title">crewsim coach console</h1>
<div id="meta">connecting...</div>
<div id="races"></div>
<h2>Boats</h2>
<table id="boats"><thead><tr><th>boat</th><th>kind</th><th>distance m</th><th>speed m/s</th>
<th>split /500 m</th><th>rate spm</th><th>seats</th><th>age s</th></tr></thead><tbody></tbody></table>
<h2>Last stroke of every seat</h2>
<table id="strokes"><thead><tr><th>boat / seat</th><th>stroke</th><th>rate spm</th><th>peak force N</th>
<th>power W</th><th></th><th>catch deg</th><th>finish deg</th><th title="this seat's catch minus the stroke seat's; - : none within 300 ms">catch vs stroke ms</th></tr></thead><tbody></tbody></table>
<h2>Processes</h2>
<table id="procs"><thead><tr><th>process</th><th>role</th><th>state</th><th>last s</th><th>detail</th></tr></thead>
<tbody></tbody></table>
<script>
"use strict";
const colors = ["#1f77b4","#d62728","#2ca02c","#ff7f0e","#9467bd","#8c564b","#e377c2","#17becf"];
function fmt(v, d) { return (v === null || v === undefined) ? "-" : Number(v).toFixed(d); }
function split(s) {
  if (s === null || s === undefined || !isFinite(s) || s <= 0 || s > 600) return "-";
  const m = Math.floor(s / 60); return m + ":" + (s - 60 * m).toFixed(1).padStart(4, "0");
}
function esc(t) { return String(t).replace(/[&<>"]/g, c => ({"&":"&amp;","<":"&lt;",">":"&gt;","\"":"&quot;"}[c])); }
function rows(id, html) { document.querySelector("#" + id + " tbody").innerHTML = html; }
function course(r) {
  const w = 900, lh = 28, n = (r.lanes || []).length, h = 30 + lh * n;
  let s = '<svg width="' + w + '" height="' + h + '" style="background:#eef5fb">';
  for (let m = 0; m <= r.distance_m; m += Math.max(50, Math.round(r.distance_m / 10 / 50) * 50)) {
    const x = 90 + (w - 230) * m / r.distance_m;
    s += '<line x1="' + x + '" y1="18" x2="' + x + '" y2="' + h + '" stroke="#ccd"/>';
    s += '<text x="' + x + '" y="13" font-size="10" text-anchor="middle">' + m + '</text>';
  }
  (r.lanes || []).forEach((ln, i) => {
    const y = 30 + lh * i + lh / 2, d = Math.min(ln.distance_m || 0, r.distance_m);
    const x = 90 + (w - 230) * d / r.distance_m;
    s += '<text x="4" y="' + (y + 4) + '" font-size="11">' + ln.lane + ' ' + esc(ln.name) + '</text>';
    s += '<rect x="' + (x - 18) + '" y="' + (y - 5) + '" width="18" height="10" rx="4" fill="' +
         colors[i % colors.length] + '"><title>' + esc(ln.name) + '</title></rect>';
    s += '<text x="' + (x + 4) + '" y="' + (y + 4) + '" font-size="10">' + fmt(ln.distance_m, 1) + ' m' +
         (ln.finished ? ' (finished)' : '') + '</text>';
  });
  return s + '</svg>';
}
function draw(j) {
  document.getElementById("title").textContent = "crewsim coach console: " + j.session;
  document.getElementById("meta").textContent = "updated " + new Date(j.wall_ns / 1e6).toLocaleTimeString();
  let rh = "";
  for (const r of j.races) {
    rh += '<h2>Race ' + esc(r.name) + ', ' + r.distance_m + ' m: ' + esc(r.phase || "not heard yet") +
          (r.t_race !== undefined && r.t_race !== null ? ', t = ' + fmt(r.t_race, 1) + ' s' : '') + '</h2>';
    if (r.lanes) rh += course(r);
    if (r.results && r.results.length) {
      rh += '<table class="results"><tr><th>place</th><th>boat</th><th>time</th></tr>' +
            r.results.map(f => '<tr><td>' + f.place + '</td><td>' + esc(f.name) + '</td><td>' + split(f.time_s) +
                          '</td></tr>').join("") + '</table>';
    }
  }
  document.getElementById("races").innerHTML = rh;
  rows("boats", j.boats.map(b => '<tr class="boat"><td>' + esc(b.name) + '</td><td>' + esc(b.kind) + '</td><td>' +
    fmt(b.distance_m, 1) + '</td><td>' + fmt(b.speed_mps, 2) + '</td><td>' + split(b.split_500_s) + '</td><td>' +
    fmt(b.rate_spm, 1) + '</td><td>' + (b.seat_present ? b.seat_present.map((p, k) => p ? (k + 1) :
    '<span class="absent">' + (k + 1) + '?</span>').join(" ") : "") + '</td><td>' +
    (b.heard ? fmt(b.age_s, 1) : '<span class="silent">not heard</span>') + '</td></tr>').join(""));
  const pmax = Math.max(1, ...j.strokes.map(s => s.mean_power_W || 0));
  rows("strokes", j.strokes.map(s => '<tr class="stroke"><td>' + esc(s.name) + ' / ' + s.seat + '</td><td>' +
    s.stroke_index + '</td><td>' + fmt(s.rate_spm, 1) + '</td><td>' + fmt(s.peak_force_N, 0) + '</td><td>' +
    fmt(s.mean_power_W, 0) + '</td><td style="text-align:left"><span class="bar" style="width:' +
    Math.round(120 * (s.mean_power_W || 0) / pmax) + 'px"></span></td><td>' + fmt(s.catch_angle_deg, 1) +
    '</td><td>' + fmt(s.finish_angle_deg, 1) + '</td><td>' + fmt(s.sync_catch_ms, 0) + '</td></tr>').join(""));
  rows("procs", j.processes.map(p => '<tr class="proc"><td>' + esc(p.process) + '</td><td>' + esc(p.role) +
    '</td><td class="' + (p.state === "silent" ? "silent" : "") + '">' + esc(p.state) + '</td><td>' +
    fmt(p.age_s, 1) + '</td><td style="text-align:left">' + esc(p.detail) + '</td></tr>').join(""));
}
function poll() {
  fetch("/state.json").then(r => r.json()).then(draw).catch(() => {}).finally(() => setTimeout(poll, 1000));
}
if (window.EventSource) {
  const es = new EventSource("/events");
  es.onmessage = e => draw(JSON.parse(e.data));
  es.onerror = () => { document.getElementById("meta").textContent = "connection lost; retrying..."; };
} else {
  poll();
}
fetch("/state.json").then(r => r.json()).then(draw).catch(() => {});
</script>
</body></html>
)HTML";
}

}  // namespace crewsim::apps
