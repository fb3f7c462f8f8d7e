/* genevakit designer: controls -> /api/evaluate -> plots, checks, animation; state in the URL.
 * Plain JavaScript, no build step; plotly.js and mechanism.js are served by the app. */
(function () {
  "use strict";
  var S = {controls: [], values: {}, extra: [], busy: false, pending: false, t0: null, anim: null,
           updates: 0, errors: 0, timings: [], query: "", geom: {key: "", wheel_path: ""},
           figs: {}};
  window.gk = S;  // for the browser tests and the benchmark
  // plotly.js loads asynchronously (index.html): the figures wait for it, nothing else does
  var plotlyReady = new Promise(function (resolve, reject) {
    if (window.Plotly) { resolve(); return; }
    var tag = document.getElementById("plotly-js");
    tag.addEventListener("load", function () { resolve(); });
    tag.addEventListener("error", function () { reject(new Error("plotly.js did not load")); });
  }).then(function () { S.plotlyAt = performance.now(); });
  // A design the page has shown is shown again from here, without asking the server (its
  // answer does not change: the server computes a design once). Query -> the whole answer.
  var ANSWERS = 64;
  S.answers = new Map();
  // Once a design has been shown for this long without a change, the page asks the server to
  // build its CAD in the background (only when no other job runs), so that "Build CAD" finds
  // it done or under way. The drawings and their verdict are shown only on the click. [ms]
  var SPECULATE_MS = 600;
  S.speculated = {};  // query -> true: asked for already
  S.ahead = {};  // query -> the CAD result built ahead of the click (the last few)
  // this server run's token (genevakit/web/guard.py): every API request carries it, in the
  // X-Geneva-Token header, or as the token parameter of a download link (no header there)
  var TOKEN = (document.querySelector("meta[name=geneva-token]") || {}).content || "";
  S.jobs = {};  // task -> the id of its job this page waits for
  var CFG = {responsive: true, displaylogo: false};
  function $(id) { return document.getElementById(id); }
  function esc(s) {
    return String(s).replace(/[&<>"]/g, function (c) {
      return {"&": "&amp;", "<": "&lt;", ">": "&gt;", "\"": "&quot;"}[c];
    });
  }
  function fmt(v, digits) {
    if (v === null || v === undefined) { return "–"; }
    if (v === "inf") { return "∞"; }
    if (v === "-inf") { return "−∞"; }
    if (typeof v !== "number") { return esc(v); }
    if (Number.isInteger(v)) { return String(v); }
    return String(Number(v.toPrecision(digits || 6)));
  }
  function api(url, opts) {
    opts = opts || {};
    var headers = {"X-Geneva-Token": TOKEN};
    Object.keys(opts.headers || {}).forEach(function (k) { headers[k] = opts.headers[k]; });
    var o = {};
    Object.keys(opts).forEach(function (k) { o[k] = opts[k]; });
    o.headers = headers;
    return fetch(url, o);
  }
  function answer(r) {  // {ok, j}: a JSON answer, or a one-line error for anything else
    return r.json().then(function (j) { return {ok: r.ok, j: j}; }, function () {
      return {ok: false, j: {error: "the server answered " + r.status}};
    });
  }
  function withToken(url) {
    return url + (url.indexOf("?") < 0 ? "?" : "&") + "token=" + encodeURIComponent(TOKEN);
  }
  function query() {
    var p = new URLSearchParams();
    S.controls.forEach(function (c) {
      var v = S.values[c.key];
      p.append(c.key, v === undefined || v === null ? "" : String(v));
    });
    S.extra.forEach(function (kv) { p.append(kv[0], kv[1]); });  // e.g. dynamics.* keys
    return p.toString();
  }

  function buildControls(schema) {
    var form = $("controls");
    var url = new URLSearchParams(location.search);
    var keys = schema.controls.map(function (c) { return c.key; });
    S.extra = [];
    url.forEach(function (v, k) { if (keys.indexOf(k) < 0) { S.extra.push([k, v]); } });
    schema.controls.forEach(function (c) {
      S.controls.push(c);
      S.values[c.key] = url.has(c.key) ? url.get(c.key) : c.value;
      var div = document.createElement("div");
      div.className = "ctl";
      div.id = "ctl-" + c.key.replace(".", "-");
      var id = "in-" + c.key.replace(".", "-");
      div.innerHTML = "<label for=\"" + id + "\">" + esc(c.label) + " <code>" + esc(c.key) +
        "</code>" + (c.unit ? " <span class=\"unit\">[" + esc(c.unit) + "]</span>" : "") +
        "</label><div class=\"row\"><input type=\"range\" aria-label=\"" + esc(c.key) +
        " slider\" min=\"" + c.slider[0] + "\" max=\"" + c.slider[1] + "\" step=\"" + c.step +
        "\"><input type=\"number\" id=\"" + id + "\" name=\"" + esc(c.key) + "\" step=\"any\"" +
        (c.optional ? " placeholder=\"" + esc(c.default_text) + "\"" : "") +
        "></div><div class=\"hint\"></div>";
      form.appendChild(div);
      var range = div.querySelector("input[type=range]");
      var num = div.querySelector("input[type=number]");
      num.value = S.values[c.key];
      if (S.values[c.key] !== "") { range.value = S.values[c.key]; }
      range.addEventListener("input", function () {
        num.value = range.value;
        changed(c.key, range.value);
      });
      num.addEventListener("change", function () {
        if (num.value !== "" && isFinite(Number(num.value))) { range.value = num.value; }
        changed(c.key, num.value === "" && num.validity.badInput ? "?" : num.value);
      });
      c.range = range; c.num = num; c.div = div;
    });
  }

  function changed(key, value) {
    S.values[key] = value;
    clearTimeout(S.specTimer);
    S.t0 = performance.now();
    if (S.anim) { S.anim.hold(true); }  // no animation frames while the page updates
    markStale();
    if (S.busy) { S.pending = true; } else { evaluate(); }
  }

  function markStale() {
    ["dynamics-section", "cad-section"].forEach(function (id) {
      var sec = $(id);
      if (sec.dataset.query && sec.dataset.query !== query()) { sec.classList.add("stale"); }
    });
  }

  function setLinks(q) {
    $("dl-toml").href = withToken("/api/download/design.toml?" + q);
    ["wheel", "driver", "assembly"].forEach(function (n) {
      $("dl-" + n).href = withToken("/api/download/" + n + ".dxf?" + q);
    });
    $("dl-zip").href = withToken("/api/download/dxf.zip?" + q);
  }

  function evaluate() {
    S.busy = true;
    var q = query();
    S.query = q;
    history.replaceState(null, "", location.pathname + "?" + q);
    setLinks(q);
    var t0 = S.t0 === null ? performance.now() : S.t0;
    S.t0 = null;
    var tf = 0;
    // the server leaves the wheel drawing out when it is the geometry the page has
    // (and each figure it draws already: the page keeps it, nothing to redraw)
    var have = Object.keys(S.figs).map(function (n) { return S.figs[n].key; }).join(" ");
    var known = S.answers.get(q);
    var asked = known ? Promise.resolve({ok: true, j: known, known: true})
      : api("/api/evaluate?" + q, {headers: {"X-Geneva-Geometry": S.geom.key,
                                             "X-Geneva-Figures": have}}).then(answer);
    asked.then(function (res) {
      tf = performance.now();
      S.fetchMs = tf - t0;  // change -> response parsed (server, network, JSON)
      if (!res.ok) { return showError(res.j.error || "request failed"); }
      return render(res.j, res.known).then(function () {
        keep(q, res.j);
        if (q === S.query) { S.specTimer = setTimeout(function () { speculate(q); }, SPECULATE_MS); }
      });
    }).catch(function (e) {
      showError("no answer from the server (" + e + ")");
    }).then(function () {
      var now = performance.now(), dt = now - t0;
      S.timings.push(dt);
      S.parts = S.parts || [];
      var part = {total: dt, fetch: S.fetchMs, render: now - tf, server: S.serverMs,
                  tables: S.tablesMs, anim: S.animMs, plots: S.plotsMs, drawn: S.plotsDrawn};
      S.parts.push(part);
      requestAnimationFrame(function () { part.frame = performance.now() - t0; });
      $("status").textContent = "updated in " + dt.toFixed(0) + " ms";
      S.busy = false;
      if (S.pending) { S.pending = false; evaluate(); } else if (S.anim) { S.anim.hold(false); }
    });
  }

  function keep(q, j) {  // j complete now: render filled in what the server left out
    S.answers.delete(q);
    S.answers.set(q, j);
    while (S.answers.size > ANSWERS) { S.answers.delete(S.answers.keys().next().value); }
  }

  function speculate(q) {  // the CAD job of the design shown, in the background (see above)
    if (q !== query() || S.speculated[q] || S.jobs.cad || S.ahead[q]) { return; }
    S.speculated[q] = true;
    api("/api/jobs/cad?" + q, {method: "POST", headers: {"X-Geneva-Speculative": "1"}})
      .then(answer).then(function (res) {
        if (res.ok && res.j.id) { follow(res.j.id, q); return; }
        delete S.speculated[q];  // declined, another job runs: ask again in a while
        S.specTimer = setTimeout(function () { speculate(q); }, 4 * SPECULATE_MS);
      }, function () { return null; });
  }

  function follow(id, q) {  // wait quietly for a job started ahead; keep its result
    api("/api/jobs/" + id).then(answer).then(function (res) {
      if (!res.ok) { return; }
      if (res.j.status === "running") { setTimeout(function () { follow(id, q); }, 250); return; }
      if (res.j.status !== "done") { delete S.speculated[q]; return; }  // superseded
      S.ahead[q] = res.j.result;
      var qs = Object.keys(S.ahead);
      if (qs.length > 4) { delete S.ahead[qs[0]]; }
    }, function () { return null; });
  }

  function buildCad() {  // a result built ahead is shown at once; else the job runs
    var q = query(), r = S.ahead[q];
    if (!r) { runJob("cad", showCad); return; }
    $("job").hidden = false;
    $("job-progress").value = 1;
    $("job-message").textContent = "cad: done";
    showCad(r, q);
  }

  function showError(msg) {
    var box = $("error");
    box.textContent = msg;
    box.hidden = false;
    ["fig-motion", "fig-slot", "checks", "anim"].forEach(function (id) {
      $(id).classList.add("stale");
    });
    $("verdict").className = "badge fail";
    $("verdict").textContent = "invalid input";
    S.errors += 1;
    document.body.dataset.errors = S.errors;
  }

  // The badge is the design's verdict (genevakit.verdict) over what was computed for the
  // current design: its slot checks, and the drawing and the dynamics once built.
  function setVerdict(source, verdict, q) {
    if (!verdict || q !== S.query || !S.verdicts || S.verdicts.query !== q) { return; }
    S.verdicts[source] = verdict;
    S.verdicts.last = source;
    showVerdict();
  }

  function showVerdict() {  // a failing one if any, else the latest
    var v = S.verdicts, parts = ["slot", "drawing", "dynamics"].map(function (k) { return v[k]; })
      .filter(function (x) { return !!x; });
    var failed = parts.filter(function (x) { return !x.passed; });
    var shown = failed.length ? failed[0] : v[v.last || "slot"];
    var el = $("verdict");
    el.className = "badge " + (failed.length ? "fail" : "pass");
    el.textContent = failed.length ? "FAIL" : "PASS";
    el.title = shown.headline;
    el.dataset.headline = shown.headline;
    $("verdict-text").textContent = shown.headline;
  }

  // A range's end in 5 significant digits, rounded inwards (a lower end up, an upper end
  // down), so that the value shown is one the validation accepts.
  function fmtEnd(v, up) {
    if (typeof v !== "number" || v === 0 || Number.isInteger(v)) { return fmt(v); }
    var q = Math.pow(10, Math.floor(Math.log10(Math.abs(v))) - 4), n = v / q;
    n = up ? Math.ceil(n - 1e-9) : Math.floor(n + 1e-9);  // an exact end stays as it is
    return String(Number((n * q).toPrecision(5)));
  }

  function renderHints(ranges) {
    S.controls.forEach(function (c) {
      var r = ranges[c.key], h = c.div.querySelector(".hint");
      if (!r) { h.textContent = ""; return; }
      var lo = r.min === null ? "−∞" : fmtEnd(r.min, true);
      var hi = r.max === null ? "∞" : fmtEnd(r.max, false);
      h.textContent = "valid: " + (r.min_inclusive ? "[" : "(") + lo + ", " + hi +
        (r.max_inclusive ? "]" : ")") + (c.unit ? " " + c.unit : "") +
        (c.optional ? "; empty: " + c.default_text : "");
    });
  }

  function react(id, fig) {  // the div gets the figure's height (responsive width only)
    var el = $(id);
    if (fig.layout.height) { el.style.height = fig.layout.height + "px"; }
    return plotlyReady.then(function () { return Plotly.react(el, fig.data, fig.layout, CFG); });
  }

  function resCell(passed) {
    return passed ? "<td class=\"res pass\"><span class=\"pass\">PASS</span></td>"
                  : "<td class=\"res fail\"><span class=\"fail\">FAIL</span></td>";
  }

  function checksTable(checks) {
    var names = [], by = {};
    ["combined", "classic"].forEach(function (k) {
      by[k] = {};
      checks[k].checks.forEach(function (c) {
        by[k][c.name] = c;
        if (names.indexOf(c.name) < 0) { names.push(c.name); }
      });
    });
    var h = "<table class=\"checks\" id=\"checks-table\"><thead><tr><th>check</th><th>unit</th>" +
      "<th>limit</th><th>classic</th><th></th><th>combined</th><th></th></tr></thead><tbody>";
    names.forEach(function (n) {
      var ref = by.combined[n] || by.classic[n], ok = true, cells = "";
      ["classic", "combined"].forEach(function (k) {
        var c = by[k][n];
        if (!c) { cells += "<td>–</td><td>n/a</td>"; return; }
        ok = ok && c.passed;
        cells += "<td class=\"num\">" + fmt(c.value) + "</td>" + resCell(c.passed);
      });
      h += "<tr class=\"" + (ok ? "pass" : "fail") + "\" data-check=\"" + esc(n) +
        "\" title=\"" + esc(ref.description) + "\"><td>" + esc(n) + "</td><td>" +
        esc(ref.unit) + "</td><td>" + esc(ref.relation) + " " + fmt(ref.limit, 4) + "</td>" +
        cells + "</tr>";
    });
    return h + "</tbody></table>";
  }

  function summary(kin) {
    var d = kin.design, pk = kin.peaks, law = kin.laws[0];
    var rows = [["crank radius b", fmt(d.crank_radius_mm), "mm"],
                ["λ = b/a", fmt(d.lambda_), ""],
                ["index time", fmt(d.engagement_time_s, 4), "s"],
                ["wheel outer radius", fmt(d.outer_radius_mm), "mm"],
                ["largest acceleration classic / combined",
                 fmt(pk.classic.eps2_max_rad_s2, 4) + " / " + fmt(pk.combined.eps2_max_rad_s2, 4),
                 "rad/s²"],
                ["acceleration at entry classic / combined",
                 fmt(pk.classic.eps2_entry_rad_s2, 4) + " / " +
                 fmt(pk.combined.eps2_entry_rad_s2, 4), "rad/s²"],
                ["synthesis: largest residual", fmt(law.max_residual, 3), ""]];
    var h = "<table><tbody>" + rows.map(function (r) {
      return "<tr><td>" + esc(r[0]) + "</td><td class=\"num\">" + r[1] + "</td><td>" +
        esc(r[2]) + "</td></tr>";
    }).join("") + "</tbody></table>";
    if (kin.notes.length) {
      h += "<ul class=\"notes\">" + kin.notes.map(function (n) {
        return "<li>" + esc(n) + "</li>";
      }).join("") + "</ul>";
    }
    return h;
  }

  function render(j, known) {
    var kin = j.kin, tr = performance.now();
    $("error").hidden = true;
    ["fig-motion", "fig-slot", "checks", "anim"].forEach(function (id) {
      $(id).classList.remove("stale");
    });
    S.verdicts = {query: S.query, slot: kin.verdict};
    showVerdict();
    $("checks").innerHTML = checksTable(kin.checks);
    $("summary").innerHTML = summary(kin);
    renderHints(j.ranges);
    S.tablesMs = performance.now() - tr;
    var a = kin.animation, ae = $("anim-error");
    ae.hidden = !(a && a.error);
    ae.textContent = a && a.error ? "no drawing of this design: " + a.error : "";
    if (S.anim) { S.anim.svg.classList.toggle("stale", !!(a && a.error)); }
    if (a && !a.error) {
      if (a.wheel_path === undefined && a.geometry === S.geom.key) {
        a.wheel_path = S.geom.wheel_path;  // the same geometry: the drawing the page has
      } else {
        S.geom = {key: a.geometry || "", wheel_path: a.wheel_path || ""};
      }
      var cad = $("cad-section");
      if (cad.dataset.query === S.query && S.cadAnimation) { a = S.cadAnimation; }
      if (S.anim) {
        S.anim.update(a);
      } else {  // held until the page is drawn (its frames would slow the first figures)
        S.anim = new window.GenevaAnimation($("anim"), a);
        S.anim.hold(true);
      }
    }
    S.kin = kin;
    var draws = [], tp = performance.now();
    S.animMs = tp - tr - S.tablesMs;
    ["motion", "slot"].forEach(function (n) {
      var key = kin.figure_keys[n], fig = kin.figures[n];
      if (S.figs[n] && S.figs[n].key === key) {  // the same figure: drawn already
        if (fig === undefined) { kin.figures[n] = S.figs[n].fig; }
        return;
      }
      S.figs[n] = {key: key, fig: fig};
      draws.push(react("fig-" + n, fig));
    });
    return Promise.all(draws).then(function () {
      S.plotsMs = performance.now() - tp;
      S.plotsDrawn = draws.length;
      S.updates += 1;
      S.serverMs = known ? 0 : j.server_ms;
      if (S.updates === 1) {  // since the navigation's start, for the benchmark
        S.firstRender = {total: performance.now(), answer: tr, plotly: S.plotlyAt};
      }
      document.body.dataset.updates = S.updates;
    });
  }

  // --- slow tasks: dynamics, CAD, report (background job + polling) -----------------------
  function runJob(task, done) {
    var q = query();
    var box = $("job");
    box.hidden = false;
    $("job-progress").value = 0;
    $("job-message").textContent = task + ": starting";
    api("/api/jobs/" + task + "?" + q, {method: "POST"}).then(answer).then(function (res) {
      if (!res.ok) { showError(res.j.error); box.hidden = true; return; }
      var old = S.jobs[task];
      if (old && old !== res.j.id) { cancelJob(old); }  // another design: not wanted now
      S.jobs[task] = res.j.id;
      poll(res.j.id, task, q, done);
    });
  }

  function cancelJob(id, keepalive) {  // the server kills its worker
    return api("/api/jobs/" + id, {method: "DELETE", keepalive: !!keepalive})
      .catch(function () { return null; });
  }

  function poll(id, task, q, done) {
    if (S.jobs[task] !== id) { return; }  // replaced by a newer job of this task
    api("/api/jobs/" + id).then(answer).then(function (res) {
      var j = res.j;
      if (S.jobs[task] !== id) { return; }
      if (!res.ok) { delete S.jobs[task]; showError(j.error); return; }
      $("job-progress").value = j.progress || 0;
      $("job-message").textContent = task + ": " + (j.message || "");
      if (j.status === "running") { setTimeout(function () { poll(id, task, q, done); }, 100); return; }
      delete S.jobs[task];
      if (j.status !== "done") {
        $("job-message").textContent = task + ": " + j.error;
        showError(j.error);
        return;
      }
      $("job-message").textContent = task + ": done";
      done(j.result, q);
    }, function (e) {
      delete S.jobs[task];
      showError("no answer from the server (" + e + ")");
    });
  }

  function showDynamics(r, q) {
    var sec = $("dynamics-section");
    sec.dataset.query = q;
    sec.classList.toggle("stale", q !== query());
    $("dynamics-note").textContent = "contact model " + r.contact_model + "; J = " +
      fmt(r.inertia_kg_m2, 5) + " kg m² (" + r.inertia_origin + "). Our sign: positive = " +
      "accelerating; the paper prints the opposite.";
    var h = "<table id=\"table2-table\"><thead><tr><th>Table 2 [deg/s²]</th><th>classic</th>" +
      "<th>combined</th><th>paper: classic</th><th>paper: new</th></tr></thead><tbody>";
    r.table2.forEach(function (row) {
      h += "<tr><td>" + esc(row.metric) + "</td><td class=\"num\">" + fmt(row.classic) +
        "</td><td class=\"num\">" + fmt(row.combined) + "</td><td class=\"num\">" +
        fmt(row.paper_classic) + "</td><td class=\"num\">" + fmt(row.paper_combined) + "</td></tr>";
    });
    $("table2").innerHTML = h + "</tbody></table>";
    react("fig-dynamics", r.figure);
    setVerdict("dynamics", r.verdict, q);
    document.body.dataset.dynamics = "1";
  }

  function showCad(r, q) {
    var sec = $("cad-section");
    sec.dataset.query = q;
    sec.classList.toggle("stale", q !== query());
    $("cad-note").textContent = "combined slot; wheel mass " + fmt(r.mass.mass_kg, 4) +
      " kg, J = " + fmt(r.mass.polar_moment_kg_m2, 5) + " kg m²";
    $("cad").innerHTML = ["wheel", "driver", "assembly"].map(function (n) {
      return "<figure>" + r.svgs[n].replace(/^<\?xml[^>]*>/, "") + "<figcaption>" + n +
        " (to scale, mm)</figcaption></figure>";
    }).join("");
    var rows = r.checks.checks.map(function (c) {
      return "<tr class=\"" + (c.passed ? "pass" : "fail") + "\"><td>" + esc(c.name) +
        "</td><td class=\"num\">" + fmt(c.value) + "</td><td>" + esc(c.unit) + "</td><td>" +
        esc(c.relation) + " " + fmt(c.limit, 4) + "</td>" + resCell(c.passed) + "</tr>";
    }).join("");
    $("cad-checks").innerHTML = "<table class=\"checks\"><thead><tr><th>drawing check</th>" +
      "<th>value</th><th>unit</th><th>limit</th><th></th></tr></thead><tbody>" + rows +
      "</tbody></table>";
    if (q === query() && S.anim) { S.cadAnimation = r.animation; S.anim.update(r.animation); }
    setVerdict("drawing", r.verdict, q);
    S.cadShownAt = performance.now();
    document.body.dataset.cad = Number(document.body.dataset.cad || 0) + 1;
  }

  function init() {
    // a page that goes away cancels the jobs it waits for
    window.addEventListener("pagehide", function () {
      Object.keys(S.jobs).forEach(function (t) { cancelJob(S.jobs[t], true); });
      S.jobs = {};
    });
    api("/api/schema").then(answer).then(function (res) {
      if (!res.ok) { showError(res.j.error); return; }
      var schema = res.j;
      $("source").textContent = "base design: " + schema.source +
        ". The URL holds the design: copy it to share.";
      buildControls(schema);
      $("run-dynamics").addEventListener("click", function () { runJob("dynamics", showDynamics); });
      $("run-cad").addEventListener("click", buildCad);
      $("run-report").addEventListener("click", function () {
        runJob("report", function (r) {
          $("job-message").innerHTML = "report: <a id=\"dl-report\" href=\"" +
            esc(withToken(r.download)) +
            "\" download>download the report</a> (" + r.size_mb + " MB)";
          $("dl-report").click();
        });
      });
      evaluate();
    });
  }
  init();
})();
