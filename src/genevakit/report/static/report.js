/* genevakit report: the figures are static SVG; a figure with a button (genevakit report
   --interactive) becomes a Plotly figure on a click, compiling the inlined plotly.js once. A
   figure without a static drawing is drawn by Plotly at once. The index animation runs in
   #anim (mechanism.js). */
(function () {
  "use strict";
  function json(id) {
    var el = document.getElementById(id);
    return el ? JSON.parse(el.textContent) : null;
  }
  var F = json("gk-figures") || {};
  function plotly() {
    if (!window.Plotly) {
      var src = document.getElementById("gk-plotly");
      if (src && src.type === "text/plain") {
        var s = document.createElement("script");
        s.text = src.textContent;
        document.head.appendChild(s);
      }
    }
    return window.Plotly;
  }
  function live(el) {
    var spec = F[el.id];
    if (!spec) { return; }
    var box = document.createElement("div");
    box.className = "plot-live";
    if (spec.layout && spec.layout.height) { box.style.height = spec.layout.height + "px"; }
    el.appendChild(box);
    el.classList.add("is-live");
    plotly().newPlot(box, spec.data, spec.layout, {responsive: true, displaylogo: false});
  }
  Array.prototype.forEach.call(document.querySelectorAll(".plot"), function (el) {
    var button = el.querySelector("button.gk-live");
    if (!el.querySelector(".plot-static")) {
      live(el);
    } else if (button) {
      button.addEventListener("click", function () {
        button.disabled = true;
        button.textContent = "loading plotly.js ...";
        setTimeout(function () { live(el); button.remove(); }, 20);  // paint the message first
      });
    }
  });
  var A = json("gk-animation");
  var anim = document.getElementById("anim");
  if (A && anim && window.GenevaAnimation) { window.gkAnimation = new window.GenevaAnimation(anim, A); }
})();
