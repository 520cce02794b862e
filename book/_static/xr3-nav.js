/* Navigation that works at every width.

   pydata-sphinx-theme 0.17 wires its sidebar toggles with document.querySelector(".primary-toggle") and
   (".secondary-toggle"): the FIRST such button of the page, which under sphinx-book-theme is the hidden one of
   the theme's own header. The buttons a reader sees (☰ and "contents" in the article's header) only showed
   their tooltip. Here every other toggle forwards its tap to the wired one: on a phone that opens the site
   navigation (or the page's contents) as a dialog, on a desktop it folds the sidebar as before. */
(function () {
  function wire() {
    ["primary", "secondary"].forEach(function (kind) {
      var buttons = Array.prototype.slice.call(document.querySelectorAll("." + kind + "-toggle"));
      var wired = buttons[0];
      buttons.slice(1).forEach(function (button) {
        button.addEventListener("click", function (event) {
          event.preventDefault();
          event.stopImmediatePropagation();
          button.blur();
          if (window.bootstrap && bootstrap.Tooltip) {     // no tooltip left standing over the dialog
            var tip = bootstrap.Tooltip.getInstance(button);
            if (tip) tip.hide();
          }
          wired.click();
        }, true);
      });
    });
    // a link of the page's contents closes the dialog, which would otherwise stay open over the section
    document.querySelectorAll("#pst-primary-sidebar-modal, #pst-secondary-sidebar-modal").forEach(function (d) {
      d.addEventListener("click", function (event) {
        var a = event.target.closest && event.target.closest("a[href]");
        if (a && d.open && a.pathname === location.pathname) setTimeout(function () { d.close(); }, 0);
      });
    });
  }
  // a table wider than its box (it scrolls sideways inside it) shows a shadow at the edge it continues past
  function overflows() {
    document.querySelectorAll(".xr3-scroll").forEach(function (box) {
      var more = box.scrollWidth > box.clientWidth + 1;
      box.classList.toggle("xr3-overflows", more && box.scrollLeft + box.clientWidth < box.scrollWidth - 1);
      if (more && !box.dataset.xr3Watched) {
        box.dataset.xr3Watched = "1";
        box.addEventListener("scroll", overflows, {passive: true});
      }
    });
  }
  // the search's result snippets from the prose only: not the folded code, its outputs or the theme's buttons
  function proseSnippets() {
    if (typeof Search === "undefined" || !Search.htmlToText || Search.xr3Prose) return;
    var original = Search.htmlToText;
    Search.htmlToText = function (htmlString, anchor) {
      var doc = new DOMParser().parseFromString(htmlString, "text/html");
      doc.querySelectorAll(".cell_input, .cell_output, .bd-header-article, .prev-next-area, .bd-sidebar-secondary, " +
                           "button, .cell summary, .xr3-verdict-box").forEach(function (e) { e.remove(); });
      return original.call(this, doc.documentElement.outerHTML, anchor);
    };
    Search.xr3Prose = true;
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", wire); else wire();
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", proseSnippets); else proseSnippets();
  window.addEventListener("load", overflows);
  window.addEventListener("resize", overflows);
  document.addEventListener("toggle", overflows, true);       // a folded table opened
})();
