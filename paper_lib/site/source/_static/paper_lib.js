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
