//! The self-contained HTML replay of a game: inline script and SVG, no
//! network. A time slider, play/pause, speed, the players, the observed
//! position and the error disk, the obstacles if any, and D(t) shown as the
//! slider moves. `#t=VALUE` in the address sets the time (used by tests).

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
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<style>
body{{font:14px sans-serif;margin:12px;color:#222}} #view{{border:1px solid #ccc;background:#fff}}
#controls{{margin:8px 0;display:flex;gap:12px;align-items:center}} #slider{{width:520px}}
.p{{fill:#1f5fbf}} .q{{fill:#d0021b}} .o{{fill:#f5a623}} .disk{{fill:none;stroke:#f5a623;stroke-width:1.5}}
.trail-p{{fill:none;stroke:#1f5fbf;stroke-width:1;opacity:.5}} .trail-q{{fill:none;stroke:#d0021b;stroke-width:1;opacity:.5}}
.obstacle{{fill:#9aa5b1}} .free{{fill:#ffffff;stroke:#333;stroke-width:.5}}
</style></head><body>
<h3 id="title"></h3>
<svg id="view" width="640" height="480" viewBox="0 0 640 480"></svg>
<div id="controls">
<button id="play">play</button>
<input id="slider" type="range" min="0" max="0" value="0" step="1">
<label>speed <select id="speed"><option>0.5</option><option selected>1</option><option>2</option><option>5</option><option>20</option></select></label>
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
for (const f of F) {{ xs.push(f[1], f[3], f[5]); ys.push(f[2], f[4], f[6]); }}
for (const r of doc.rings) for (const p of r) {{ xs.push(p[0]); ys.push(p[1]); }}
const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
const s = 0.9 * Math.min(640 / Math.max(x1 - x0, 1e-9), 480 / Math.max(y1 - y0, 1e-9));
const X = x => 32 + (x - x0) * s, Y = y => 448 - (y - y0) * s;
const NS = "http://www.w3.org/2000/svg";
function el(name, attrs) {{ const e = document.createElementNS(NS, name); for (const k in attrs) e.setAttribute(k, attrs[k]); svg.appendChild(e); return e; }}
if (doc.rings.length) {{
  el("rect", {{class: "obstacle", x: 0, y: 0, width: 640, height: 480}});
  el("path", {{class: "free", "fill-rule": "evenodd", d: doc.rings.map(r => "M" + r.map(p => X(p[0]) + "," + Y(p[1])).join("L") + "Z").join(" ")}});
}}
const trailP = el("polyline", {{class: "trail-p"}}), trailQ = el("polyline", {{class: "trail-q"}});
const disk = el("circle", {{class: "disk"}}), o = el("circle", {{class: "o", r: 3}});
const p = el("circle", {{class: "p", r: 5}}), q = el("circle", {{class: "q", r: 5}});
function show(k) {{
  k = Math.max(0, Math.min(F.length - 1, k | 0)); slider.value = k; const f = F[k];
  p.setAttribute("cx", X(f[1])); p.setAttribute("cy", Y(f[2]));
  q.setAttribute("cx", X(f[3])); q.setAttribute("cy", Y(f[4]));
  o.setAttribute("cx", X(f[5])); o.setAttribute("cy", Y(f[6]));
  disk.setAttribute("cx", X(f[3])); disk.setAttribute("cy", Y(f[4])); disk.setAttribute("r", f[8] * s);
  trailP.setAttribute("points", F.slice(0, k + 1).map(g => X(g[1]) + "," + Y(g[2])).join(" "));
  trailQ.setAttribute("points", F.slice(0, k + 1).map(g => X(g[3]) + "," + Y(g[4])).join(" "));
  document.getElementById("tval").textContent = String(f[0]);
  document.getElementById("dval").textContent = String(f[7]);
  document.getElementById("rval").textContent = String(f[8]);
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
"#
    )
}
