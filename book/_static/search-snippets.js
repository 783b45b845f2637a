/* Search results whose summaries show their mathematics typeset, not as TeX source.

   Sphinx's search page (searchtools.js) fetches each found page and shows some 240 characters of its
   textContent around the word searched for; the book's formulas are TeX in that text (MathJax typesets
   them only when the page itself is open), so a summary read "\(C_1 = (K_n + K_t)/(\sqrt{2} R)\)".
   This replaces Search.makeSearchSummary: the page's text is read as pieces of words and of formulas,
   the window around the word is cut between formulas, never inside one, and each formula is typeset by
   MathJax (which bookparts' searchsnippets extension loads on the search page). A formula of several
   lines (an aligned display) would not fit a summary line: it shows as "[equation]".
   Loaded deferred, after searchtools.js and before the search runs (DOMContentLoaded). */
(function () {
  "use strict";
  if (typeof Search === "undefined") { return; }

  var BEFORE = 120, WIDTH = 240;

  // the TeX of a formula element (display or inline) without its delimiters and its equation number
  function formula(el) {
    var copy = el.cloneNode(true);
    copy.querySelectorAll(".eqno, .headerlink").forEach(function (e) { e.remove(); });
    var tex = copy.textContent.trim();
    tex = tex.replace(/^\\\(|\\\)$/g, "").replace(/^\\\[|\\\]$/g, "").replace(/^\$\$?|\$\$?$/g, "").trim();
    var lines = /\\\\|\\begin\{(aligned|align|split|array|matrix|bmatrix|pmatrix|gathered|cases)/.test(tex);
    return {tex: tex, long: lines || tex.length > 160};
  }

  // the page's words and formulas in reading order: [{text}] and [{tex, long}]
  function pieces(root) {
    var out = [];
    (function walk(node) {
      if (node.nodeType === Node.TEXT_NODE) { out.push({text: node.nodeValue}); return; }
      if (node.nodeType !== Node.ELEMENT_NODE) { return; }
      if (node.classList.contains("math")) { out.push(formula(node)); return; }
      node.childNodes.forEach(walk);
    })(root);
    return out;
  }

  function content(htmlString, anchor) {
    var page = new DOMParser().parseFromString(htmlString, "text/html");
    // folded code (the page's own plotting and checking, not what it teaches) is not quoted either
    [".headerlink", "script", "style", ".tag_hide-input .cell_input", ".tag_hide-cell .cell_input"].forEach(function (q) {
      page.querySelectorAll(q).forEach(function (el) { el.remove(); });
    });
    return (anchor && page.querySelector('[role="main"] ' + anchor)) || page.querySelector('[role="main"]');
  }

  function typeset(summary, attempts) {
    var mj = window.MathJax;
    if (mj && mj.typesetPromise && mj.startup && mj.startup.promise) {
      mj.startup.promise.then(function () { return mj.typesetPromise([summary]); });
    } else if (attempts > 0) {
      setTimeout(function () { typeset(summary, attempts - 1); }, 100);
    }
  }

  Search.makeSearchSummary = function (htmlText, keywords, anchor) {
    var root = content(htmlText, anchor);
    if (!root) { return null; }
    var parts = pieces(root), text = "";
    parts.forEach(function (p) {  // one string to find the word in, with each piece's place in it
      p.start = text.length;
      text += p.text !== undefined ? p.text.replace(/\s+/g, " ") : " " + p.tex + " ";
      p.end = text.length;
    });
    if (!text.trim()) { return null; }
    var lower = text.toLowerCase();
    var found = Array.from(keywords).map(function (k) { return lower.indexOf(k.toLowerCase()); })
      .filter(function (i) { return i > -1; }).slice(-1)[0];
    var from = Math.max((found === undefined ? 0 : found) - BEFORE, 0), to = from + WIDTH;
    var summary = document.createElement("p");
    summary.classList.add("context");
    var shown = [];
    parts.forEach(function (p) {
      if (p.end <= from || p.start >= to) { return; }
      if (p.text !== undefined) {
        shown.push(document.createTextNode(text.slice(Math.max(p.start, from), Math.min(p.end, to))));
      } else if (p.long) {
        var marker = document.createElement("em");
        marker.textContent = " [equation] ";
        shown.push(marker);
      } else {
        var math = document.createElement("span");
        math.className = "math notranslate nohighlight";
        math.textContent = "\\(" + p.tex + "\\)";
        shown.push(math);
      }
    });
    if (from > 0) { summary.appendChild(document.createTextNode("...")); }
    shown.forEach(function (n) { summary.appendChild(n); });
    if (to < text.length) { summary.appendChild(document.createTextNode("...")); }
    summary.normalize();
    typeset(summary, 100);
    return summary;
  };
})();
