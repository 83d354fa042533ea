//! The self-contained HTML replay of a game: inline script and SVG, no
//! network. A time slider, play/pause, speed, the players, the observed
//! position and the error disk, the obstacles if any, a legend, zoom (the
//! wheel or the buttons) and pan (dragging), a picture that fills the
//! window's width, and t, D and the error radius shown to 4 significant
//! digits as the slider moves (exact in each number's `data-value`).
//! `#t=VALUE` in the address sets the time (used by tests).

use super::palette;

/// One frame: t, P, Q, Q~ (first two coordinates), D and the error radius.
pub(crate) struct Frame {
    pub t: f64,
    pub p: [f64; 2],
    pub q: [f64; 2],
    pub o: [f64; 2],
    pub d: f64,
    pub radius: f64,
}

/// Every ring of a domain (outer and holes), as [`replay`] draws them.
pub(crate) fn domain_rings(domain: &trackability_geometry::Domain) -> Vec<Vec<[f64; 2]>> {
    domain
        .polygons()
        .iter()
        .flat_map(|p| std::iter::once(&p.outer).chain(p.holes.iter()))
        .map(|h| h.iter().map(|q| [q.x, q.y]).collect())
        .collect()
}

/// The page for these frames (at most `max_frames` kept, evenly spread,
/// the last one always) and the domain's rings (outer and holes; free
/// space is drawn where an odd number of them wind, obstacles around).
pub(crate) fn replay(
    title: &str,
    frames: &[Frame],
    rings: &[Vec<[f64; 2]>],
    max_frames: usize,
) -> String {
    let step = frames.len().div_ceil(max_frames.max(1)).max(1);
    let mut keep: Vec<&Frame> = frames.iter().step_by(step).collect();
    if let Some(last) = frames.last() {
        if !std::ptr::eq(*keep.last().unwrap_or(&last), last) {
            keep.push(last);
        }
    }
    let data: Vec<serde_json::Value> = keep
        .iter()
        .map(|f| {
            serde_json::json!([f.t, f.p[0], f.p[1], f.q[0], f.q[1], f.o[0], f.o[1], f.d, f.radius])
        })
        .collect();
    let doc = serde_json::json!({"title": title, "frames": data, "rings": rings});
    let json = doc.to_string().replace("</", "<\\/");
    let style = format!(
        ".p{{fill:{blue}}} .q{{fill:{ver}}} .o{{fill:{ora}}} .disk{{fill:none;stroke:{ora};stroke-width:1.5}} \
         .trail-p{{fill:none;stroke:{blue};stroke-width:1.5}} .trail-q{{fill:none;stroke:{ver};stroke-width:1;opacity:.6}}",
        blue = palette::hex(palette::BLUE),
        ver = palette::hex(palette::VERMILLION),
        ora = palette::hex(palette::ORANGE)
    );
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width">
<title>{title}</title>
<style>
body{{font:14px sans-serif;margin:12px;color:#222}}
#view{{border:1px solid #ccc;background:#fff;width:100%;height:70vh;display:block;cursor:grab;touch-action:none}}
#controls{{margin:8px 0;display:flex;gap:12px;align-items:center;flex-wrap:wrap}} #slider{{flex:1;min-width:200px}}
{style}
.obstacle{{fill:#b4b4b4}} .free{{fill:#ffffff;stroke:#333;stroke-width:.5}}
#view *{{vector-effect:non-scaling-stroke}}
#legend{{display:flex;gap:16px;flex-wrap:wrap;margin:6px 0}} #legend span.sw{{display:inline-block;width:14px;height:14px;margin-right:4px;vertical-align:middle;border-radius:7px}}
</style></head><body>
<h3 id="title"></h3>
<div id="legend">
<span><span class="sw" style="background:{blue}"></span>tracker P (its path)</span>
<span><span class="sw" style="background:{ver}"></span>target Q (its path)</span>
<span><span class="sw" style="background:{ora}"></span>report Q~</span>
<span><span class="sw" style="border:2px solid {ora};width:10px;height:10px"></span>error disk around Q</span>
<span id="legend-obstacles"><span class="sw" style="background:#b4b4b4;border-radius:0"></span>obstacles</span>
</div>
<svg id="view" viewBox="0 0 640 480"></svg>
<div id="controls">
<button id="play">play</button>
<input id="slider" type="range" min="0" max="0" value="0" step="1">
<label>speed <select id="speed"><option>0.5</option><option selected>1</option><option>2</option><option>5</option><option>20</option></select></label>
<button id="zoom-in" title="zoom in (or the mouse wheel)">+</button><button id="zoom-out" title="zoom out">&minus;</button><button id="zoom-reset" title="show everything">reset</button>
<span>drag to pan</span>
</div>
<div>t = <span id="tval"></span> &nbsp; D = <span id="dval"></span> &nbsp; error radius = <span id="rval"></span></div>
<script id="data" type="application/json">{json}</script>
<script>
"use strict";
const doc = JSON.parse(document.getElementById("data").textContent);
const F = doc.frames;
document.getElementById("title").textContent = doc.title;
const svg = document.getElementById("view"), slider = document.getElementById("slider");
slider.max = F.length - 1;
let xs = [], ys = [];
for (const f of F) {{ xs.push(f[1], f[3], f[5], f[3] - f[8], f[3] + f[8]); ys.push(f[2], f[4], f[6], f[4] - f[8], f[4] + f[8]); }}
for (const r of doc.rings) for (const p of r) {{ xs.push(p[0]); ys.push(p[1]); }}
const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
// World to picture units: the whole scene (error disks included) fits 640 x 480 with a margin.
const s = 0.9 * Math.min(640 / Math.max(x1 - x0, 1e-9), 480 / Math.max(y1 - y0, 1e-9));
const X = x => 320 + (x - (x0 + x1) / 2) * s, Y = y => 240 - (y - (y0 + y1) / 2) * s;
const NS = "http://www.w3.org/2000/svg";
function el(name, attrs) {{ const e = document.createElementNS(NS, name); for (const k in attrs) e.setAttribute(k, attrs[k]); svg.appendChild(e); return e; }}
if (doc.rings.length) {{
  el("rect", {{class: "obstacle", x: -1e5, y: -1e5, width: 2e5, height: 2e5}});
  el("path", {{class: "free", "fill-rule": "evenodd", d: doc.rings.map(r => "M" + r.map(p => X(p[0]) + "," + Y(p[1])).join("L") + "Z").join(" ")}});
}} else {{
  document.getElementById("legend-obstacles").remove();
}}
const trailQ = el("polyline", {{class: "trail-q"}}), trailP = el("polyline", {{class: "trail-p"}});
const disk = el("circle", {{class: "disk"}}), o = el("circle", {{class: "o"}});
const q = el("circle", {{class: "q"}}), p = el("circle", {{class: "p"}});
// Zoom and pan: the viewBox; markers keep their size on screen.
let view = [0, 0, 640, 480];
function setView(v) {{
  view = v; svg.setAttribute("viewBox", v.join(" "));
  const z = v[2] / 640;
  p.setAttribute("r", 5 * z); q.setAttribute("r", 5 * z); o.setAttribute("r", 3 * z);
}}
function zoom(f, cx, cy) {{
  const w = view[2] * f, h = view[3] * f;
  setView([cx - (cx - view[0]) * f, cy - (cy - view[1]) * f, w, h]);
}}
function toView(ev) {{ const pt = svg.createSVGPoint(); pt.x = ev.clientX; pt.y = ev.clientY; return pt.matrixTransform(svg.getScreenCTM().inverse()); }}
svg.addEventListener("wheel", ev => {{ ev.preventDefault(); const c = toView(ev); zoom(ev.deltaY < 0 ? 0.8 : 1.25, c.x, c.y); }}, {{passive: false}});
let drag = null;
svg.addEventListener("pointerdown", ev => {{ drag = toView(ev); svg.setPointerCapture(ev.pointerId); svg.style.cursor = "grabbing"; }});
svg.addEventListener("pointermove", ev => {{ if (!drag) return; const c = toView(ev); setView([view[0] - (c.x - drag.x), view[1] - (c.y - drag.y), view[2], view[3]]); }});
svg.addEventListener("pointerup", () => {{ drag = null; svg.style.cursor = "grab"; }});
const centre = () => [view[0] + view[2] / 2, view[1] + view[3] / 2];
document.getElementById("zoom-in").addEventListener("click", () => zoom(0.5, ...centre()));
document.getElementById("zoom-out").addEventListener("click", () => zoom(2, ...centre()));
document.getElementById("zoom-reset").addEventListener("click", () => setView([0, 0, 640, 480]));
setView(view);
// Numbers to 4 significant digits; the exact value in data-value.
function fmt(v) {{ const a = Math.abs(v); return (a !== 0 && (a >= 1e5 || a < 1e-3)) ? v.toExponential(3) : String(Number(v.toPrecision(4))); }}
function put(id, v) {{ const e = document.getElementById(id); e.textContent = fmt(v); e.dataset.value = String(v); }}
function show(k) {{
  k = Math.max(0, Math.min(F.length - 1, k | 0)); slider.value = k; const f = F[k];
  p.setAttribute("cx", X(f[1])); p.setAttribute("cy", Y(f[2]));
  q.setAttribute("cx", X(f[3])); q.setAttribute("cy", Y(f[4]));
  o.setAttribute("cx", X(f[5])); o.setAttribute("cy", Y(f[6]));
  disk.setAttribute("cx", X(f[3])); disk.setAttribute("cy", Y(f[4])); disk.setAttribute("r", f[8] * s);
  trailP.setAttribute("points", F.slice(0, k + 1).map(g => X(g[1]) + "," + Y(g[2])).join(" "));
  trailQ.setAttribute("points", F.slice(0, k + 1).map(g => X(g[3]) + "," + Y(g[4])).join(" "));
  put("tval", f[0]); put("dval", f[7]); put("rval", f[8]);
}}
function frameAt(t) {{ let lo = 0, hi = F.length - 1; while (lo < hi) {{ const m = (lo + hi + 1) >> 1; if (F[m][0] <= t) lo = m; else hi = m - 1; }} return lo; }}
slider.addEventListener("input", () => show(+slider.value));
let timer = null;
document.getElementById("play").addEventListener("click", () => {{
  if (timer) {{ clearInterval(timer); timer = null; document.getElementById("play").textContent = "play"; return; }}
  document.getElementById("play").textContent = "pause";
  timer = setInterval(() => {{
    const speed = +document.getElementById("speed").value, t = F[+slider.value][0] + 0.05 * speed;
    if (+slider.value >= F.length - 1) {{ clearInterval(timer); timer = null; document.getElementById("play").textContent = "play"; return; }}
    show(Math.max(+slider.value + 1, frameAt(t)));
  }}, 50);
}});
function fromHash() {{ const m = /t=([0-9.eE+-]+)/.exec(location.hash); show(m ? frameAt(+m[1]) : 0); }}
window.addEventListener("hashchange", fromHash);
fromHash();
</script></body></html>
"#,
        blue = palette::hex(palette::BLUE),
        ver = palette::hex(palette::VERMILLION),
        ora = palette::hex(palette::ORANGE)
    )
}
