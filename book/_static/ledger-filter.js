/* The ledger page's filter: show the claims of one status, one section of the paper, or whose text
   (id, where, statement, values, reason) contains every word typed. Offline, no library: it reads the
   cards the page already holds (.ledger-claim, classed ledger-<status>, inside the section of its group).
   The form is the page's <div id="ledger-filter"> (book/ledger.md); bookparts adds this script to that page only. */
(function () {
  "use strict";

  function ready(fn) {
    if (document.readyState !== "loading") { fn(); } else { document.addEventListener("DOMContentLoaded", fn); }
  }

  // the text a reader would search: the claim's id and the card's words (read when the page loads, before or
  // after MathJax has typeset it: the formulas' TeX source or their spoken form, both hold the symbols' names)
  function searchText(card) {
    return (card.id.replace(/^claim-/, "") + " " + card.textContent).toLowerCase().replace(/\s+/g, " ");
  }

  ready(function () {
    var form = document.getElementById("ledger-filter");
    if (!form) { return; }
    var cards = Array.prototype.slice.call(document.querySelectorAll(".sd-card.ledger-claim"));
    var sections = [];
    cards.forEach(function (card) {
      var section = card.closest("section");
      card._section = section ? section.id : "";
      card._status = (card.className.match(/ledger-(reproduced|by-construction|differs|not-reproducible-here|not-comparable|pending)/) || ["", ""])[1];
      if (section && sections.indexOf(section) < 0) { sections.push(section); }
      card._text = searchText(card);
    });

    var statusSelect = form.querySelector("#ledger-filter-status");
    var sectionSelect = form.querySelector("#ledger-filter-section");
    var textInput = form.querySelector("#ledger-filter-text");
    var count = form.querySelector("#ledger-filter-count");
    var reset = form.querySelector("#ledger-filter-reset");

    sections.forEach(function (section) {
      var heading = section.querySelector("h2");
      var option = document.createElement("option");
      option.value = section.id;
      option.textContent = heading ? heading.textContent.replace(/#$/, "").trim() : section.id;
      sectionSelect.appendChild(option);
    });

    function apply() {
      var status = statusSelect.value, section = sectionSelect.value;
      var words = textInput.value.toLowerCase().split(/\s+/).filter(Boolean);
      var shown = 0;
      cards.forEach(function (card) {
        var ok = (!status || card._status === status) && (!section || card._section === section) &&
          words.every(function (w) { return card._text.indexOf(w) >= 0; });
        card.hidden = !ok;
        card.style.display = ok ? "" : "none";
        if (ok) { shown += 1; }
      });
      sections.forEach(function (s) {
        var any = Array.prototype.some.call(s.querySelectorAll(".sd-card.ledger-claim"), function (c) { return !c.hidden; });
        s.style.display = any ? "" : "none";
      });
      count.textContent = shown === cards.length ? "all " + cards.length + " claims shown"
        : shown + " of " + cards.length + " claims shown";
    }

    [statusSelect, sectionSelect].forEach(function (e) { e.addEventListener("change", apply); });
    textInput.addEventListener("input", apply);
    reset.addEventListener("click", function () {
      statusSelect.value = ""; sectionSelect.value = ""; textInput.value = ""; apply();
    });
    form.hidden = false;
    apply();
  });
})();
