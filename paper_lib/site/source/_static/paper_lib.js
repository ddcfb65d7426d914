// A link to a figure opens it at full size: Sphinx makes every link to a local file a download
// (the `download` attribute), which for an image would save it instead of showing it.
document.addEventListener("DOMContentLoaded", () => {
  for (const a of document.querySelectorAll("a.download")) {
    if (/\.(png|gif|svg|jpe?g)$/i.test(a.getAttribute("href") || "")) a.removeAttribute("download");
  }
});
