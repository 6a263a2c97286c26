// Compile problems where the reader sees them: a list of file:line links beneath the
// editor, and the open file's own problems marked on their lines.
import { setDiagnostics } from "@codemirror/lint";

/** The problems ({file, line, message}) into `list` (the `title` shown while there are
 * any), each link calling `go(problem)`; those of the open `file` marked in `editor`. */
export function showProblemsIn(list, title, problems, editor, file, go) {
  list.replaceChildren(
    ...problems.map((p) => {
      const item = document.createElement("li");
      const link = Object.assign(document.createElement("a"), { href: "#", textContent: `${p.file}:${p.line}` });
      link.addEventListener("click", (event) => {
        event.preventDefault();
        go(p);
      });
      item.append(link, `: ${p.message}`);
      return item;
    }),
  );
  title.hidden = !problems.length;
  const doc = editor.state.doc;
  const here = problems
    .filter((p) => p.file === file)
    .map((p) => {
      const line = doc.line(Math.min(Math.max(p.line, 1), doc.lines));
      return { from: line.from, to: line.to, severity: "error", message: p.message };
    });
  editor.dispatch(setDiagnostics(editor.state, here));
}
