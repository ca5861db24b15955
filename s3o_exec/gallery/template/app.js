"use strict";
(function () {
  const data = JSON.parse(document.getElementById("gallery-data").textContent);
  const $ = (s, r) => (r || document).querySelector(s);
  const $$ = (s, r) => Array.from((r || document).querySelectorAll(s));
  const parts = data.partitions.map((p) => p.dir);
  let current = data.initial || parts[0];

  function select(dir) {
    if (!parts.includes(dir)) return;
    current = dir;
    $$(".layer").forEach((g) => g.classList.toggle("hidden", g.id !== "layer-" + dir));
    $$("[data-part]").forEach((e) => e.classList.toggle("hidden", e.dataset.part !== dir));
    $$("#part-tabs button").forEach((b) => b.setAttribute("aria-selected", String(b.dataset.dir === dir)));
    showFile($("#file-tabs button[aria-selected=true]")?.dataset.file || "domain.pddl");
  }
  function showFile(name) {
    $$("#file-tabs button").forEach((b) => b.setAttribute("aria-selected", String(b.dataset.file === name)));
    $("#code").textContent = data.files[current][name];
  }
  $$("#part-tabs button").forEach((b) => b.addEventListener("click", () => select(b.dataset.dir)));
  $$("#file-tabs button").forEach((b) => b.addEventListener("click", () => showFile(b.dataset.file)));
  document.addEventListener("keydown", (ev) => {
    if (ev.target && ev.target.tagName === "INPUT" && ev.target.type === "range") return;
    const i = parts.indexOf(current);
    if (ev.key === "ArrowRight" || ev.key === "n") select(parts[(i + 1) % parts.length]);
    else if (ev.key === "ArrowLeft" || ev.key === "p") select(parts[(i - 1 + parts.length) % parts.length]);
    else if (/^[1-9]$/.test(ev.key)) select(parts[Number(ev.key) - 1]);
    else if (ev.key === " " && run) { ev.preventDefault(); toggle(); }
  });
  const heatSel = $("#heat-select");
  if (heatSel) heatSel.addEventListener("change", () => {
    $$(".heat").forEach((img) => img.classList.toggle("hidden", img.id !== heatSel.value));
  });

  // playback
  const run = data.run;
  let playing = false, last = 0, t = 0;
  function poseAt(time) {
    const tr = run.track;
    if (time <= tr[0][0]) return [tr[0][1], tr[0][2], 0];
    let lo = 0, hi = tr.length - 1;
    if (time >= tr[hi][0]) return [tr[hi][1], tr[hi][2], hi];
    while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (tr[mid][0] <= time) lo = mid; else hi = mid; }
    // the last point at or before `time` among equal times: stay on the logged pose
    const a = tr[lo], b = tr[hi];
    const f = b[0] > a[0] ? (time - a[0]) / (b[0] - a[0]) : 1;
    return [a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]), lo];
  }
  const svgXY = (x, y) => [100 * (x - data.x0), 100 * (data.y1 - y)];
  function show(time) {
    t = time;
    const [x, y, k] = poseAt(time);
    const [u, v] = svgXY(x, y);
    const robot = $("#robot");
    robot.setAttribute("cx", u.toFixed(1)); robot.setAttribute("cy", v.toFixed(1));
    robot.dataset.x = x.toFixed(4); robot.dataset.y = y.toFixed(4);
    const pts = run.track.slice(0, k + 1).map((p) => svgXY(p[1], p[2]).map((c) => c.toFixed(1)).join(","));
    pts.push(u.toFixed(1) + "," + v.toFixed(1));
    $("#driven").setAttribute("points", pts.join(" "));
    const sensed = new Set();
    $$("#events circle.ev").forEach((c) => c.classList.toggle("hidden", Number(c.dataset.t) > time));
    let now = null;
    $$("#log li").forEach((li) => {
      li.classList.remove("now");
      if (Number(li.dataset.t) <= time) {
        now = li;
        if (li.dataset.sensed) li.dataset.sensed.split(",").forEach((s) => sensed.add(s));
      }
    });
    if (now) now.classList.add("now");
    $$(".obstacle.unmapped").forEach((o) => o.classList.toggle("sensed", sensed.has(o.dataset.id)));
    $("#clock").textContent = time.toFixed(1) + " / " + run.end.toFixed(1) + " s";
    const slider = $("#slider");
    if (Number(slider.value) !== time) slider.value = String(time);
  }
  function frame(now) {
    if (!playing) return;
    const dt = (now - last) / 1000; last = now;
    let next = t + dt * run.speedup;
    if (next >= run.end) { next = run.end; playing = false; $("#play").textContent = "Play"; }
    show(next);
    if (playing) requestAnimationFrame(frame);
  }
  function toggle() {
    playing = !playing;
    $("#play").textContent = playing ? "Pause" : "Play";
    if (playing) { if (t >= run.end) show(0); last = performance.now(); requestAnimationFrame(frame); }
  }
  if (run) {
    $("#play").addEventListener("click", toggle);
    $("#slider").addEventListener("input", (ev) => { playing = false; $("#play").textContent = "Play"; show(Number(ev.target.value)); });
    show(0);
  }
  if (parts.length) select(current);
  window.s3oGallery = { select, show, poseAt, svgXY };
})();
