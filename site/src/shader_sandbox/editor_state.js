// The Shader Sandbox's code editor (CodeMirror): GLSL highlighted as C, a dark theme, a
// bound on a file's length, and a callback on every change of the text.
import { EditorView, basicSetup } from "codemirror";
import { EditorState } from "@codemirror/state";
import { cpp } from "@codemirror/lang-cpp";
import { MAX_FILE } from "./edits.js";

const darkTheme = EditorView.theme(
  {
    "&": { backgroundColor: "#0b0e13", color: "#d9dee5", height: "32rem" },
    ".cm-content": { caretColor: "#ffc870" },
    ".cm-gutters": { backgroundColor: "#171c24", color: "#98a2ae", border: "none" },
    ".cm-activeLine": { backgroundColor: "#171c2480" },
    ".cm-scroller": { fontFamily: "ui-monospace, 'DejaVu Sans Mono', monospace", fontSize: "0.85rem" },
  },
  { dark: true },
);

/** An editor state for one file's text. A change that would make it longer than MAX_FILE
 * is refused before it is checked or compiled (`refuse(length)` says so); every other
 * change of the text calls `changed(text)`. */
export function editorState(text, { refuse, changed }) {
  return EditorState.create({
    doc: text,
    extensions: [
      basicSetup,
      cpp(),
      darkTheme,
      EditorState.changeFilter.of((tr) => {
        if (tr.newDoc.length <= MAX_FILE) return true;
        refuse(tr.newDoc.length);
        return false;
      }),
      EditorView.updateListener.of((update) => {
        if (update.docChanged) changed(update.state.doc.toString());
      }),
    ],
  });
}
