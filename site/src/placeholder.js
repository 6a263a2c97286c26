// Until the article lands, the page lists the passes of the shared shader manifest, so
// that the build already reads shaders/ from its one place.
import manifest from "../../shaders/manifest.json";

const list = document.getElementById("passes");
for (const [name, pass] of Object.entries(manifest.passes)) {
  const item = document.createElement("li");
  item.textContent = `${name}: ${pass.meaning}`;
  list.append(item);
}
