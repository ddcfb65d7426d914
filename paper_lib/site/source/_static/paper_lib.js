// A link to a figure opens it at full size: Sphinx makes every link to a local file a download
// (the `download` attribute), which for an image would save it instead of showing it.
document.addEventListener("DOMContentLoaded", () => {
  for (const a of document.querySelectorAll("a.download")) {
    if (/\.(png|gif|svg|jpe?g)$/i.test(a.getAttribute("href") || "")) a.removeAttribute("download");
  }
});

// On the landing page each cell carries its column's name, which the phone layout shows above
// it (paper_lib.css).
document.addEventListener("DOMContentLoaded", () => {
  for (const table of document.querySelectorAll(".paper-lib-landing table")) {
    const names = [...table.querySelectorAll("thead th")].map(th => th.textContent.trim());
    for (const row of table.querySelectorAll("tbody tr")) {
      [...row.children].forEach((cell, i) => { if (names[i]) cell.dataset.label = names[i]; });
    }
  }
});

// The gallery's table of figures is a grid of cards on the site (paper_lib.css): each figure's
// thumbnails over its caption, ours and the notebook that made it.
document.addEventListener("DOMContentLoaded", () => {
  if (!/\/docs\/gallery\.html$/.test(location.pathname)) return;
  const table = document.querySelector("article table");
  if (table) table.classList.add("paper-lib-gallery");
});
