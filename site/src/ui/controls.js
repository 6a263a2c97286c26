// Form controls built from the manifest: a labelled range input (with its value shown)
// for each number, a select for each enum. Every one works from the keyboard as native
// inputs do, and says its unit and meaning.
import { params } from "../gl/params.js";

let counter = 0;

// Counts that span two decades or more (samples 1 to 4096, steps, frames) move on a
// logarithmic scale: equal slider travel, equal ratio. The input then runs over
// LOG_POSITIONS positions and holds the parameter's value in data-value and aria-valuetext.
const LOG_POSITIONS = 1000;

export function logScale(p) {
  return p.type === "int" && p.min >= 1 && p.max / p.min >= 100;
}

function logValue(p, position) {
  return Math.round(p.min * (p.max / p.min) ** (position / LOG_POSITIONS));
}

function logPosition(p, value) {
  return Math.round((LOG_POSITIONS * Math.log(value / p.min)) / Math.log(p.max / p.min));
}

function labelled(name, control, extra = null) {
  const p = params[name];
  const row = document.createElement("div");
  row.className = "control";
  const id = `${name}-${(counter += 1)}`;
  control.id = id;
  control.name = name;
  const label = document.createElement("label");
  label.htmlFor = id;
  label.textContent = name.replace(/_/g, " ");
  label.title = p.meaning;
  const help = document.createElement("span");
  help.className = "help";
  help.id = `${id}-help`;
  help.textContent = p.unit ? `${p.meaning} (${p.unit})` : p.meaning;
  control.setAttribute("aria-describedby", help.id);
  row.append(label, control);
  if (extra) row.append(extra);
  row.append(help);
  return row;
}

/** A control for a manifest parameter; onInput(name, value) on every change. */
export function paramControl(name, value, onInput) {
  const p = params[name];
  if (p.type === "enum") {
    const select = document.createElement("select");
    for (const option of p.options) select.add(new Option(option, option));
    select.value = value;
    select.addEventListener("input", () => onInput(name, select.value));
    return { element: labelled(name, select), set: (v) => (select.value = v) };
  }
  if (p.type !== "float" && p.type !== "int") throw new Error(`no control for ${p.type} parameter ${name}`);
  if (logScale(p)) return logControl(name, value, onInput);
  const input = document.createElement("input");
  input.type = "range";
  input.min = p.min;
  input.max = p.max;
  input.step = p.step;
  input.value = value;
  const output = document.createElement("output");
  output.htmlFor = input.id;
  const show = () => (output.textContent = input.value);
  show();
  input.addEventListener("input", () => {
    show();
    onInput(name, p.type === "int" ? parseInt(input.value, 10) : parseFloat(input.value));
  });
  const row = labelled(name, input, output);
  return {
    element: row,
    set: (v) => {
      input.value = v;
      show();
    },
  };
}

function logControl(name, value, onInput) {
  const p = params[name];
  const input = Object.assign(document.createElement("input"), { type: "range", min: 0, max: LOG_POSITIONS, step: 1 });
  const output = document.createElement("output");
  const show = (v) => {
    input.dataset.value = String(v);
    input.setAttribute("aria-valuetext", `${v} ${p.unit}`.trim());
    output.textContent = String(v);
  };
  const set = (v) => {
    input.value = String(logPosition(p, v));
    show(v);
  };
  set(value);
  input.addEventListener("input", () => {
    const v = logValue(p, +input.value);
    show(v);
    onInput(name, v);
  });
  const row = labelled(name, input, output);
  output.htmlFor = input.id;
  return { element: row, set };
}

/** A plain labelled range input for a control that is not a shader parameter. */
export function rangeControl({ name, label, min, max, step, value, unit, meaning }, onInput) {
  const row = document.createElement("div");
  row.className = "control";
  const id = `${name}-${(counter += 1)}`;
  const lab = document.createElement("label");
  lab.htmlFor = id;
  lab.textContent = label;
  const input = Object.assign(document.createElement("input"), { type: "range", id, name, min, max, step, value });
  const output = document.createElement("output");
  const show = () => (output.textContent = `${input.value}${unit}`);
  show();
  const help = document.createElement("span");
  help.className = "help";
  help.id = `${id}-help`;
  help.textContent = meaning;
  input.setAttribute("aria-describedby", help.id);
  input.addEventListener("input", () => {
    show();
    onInput(parseFloat(input.value));
  });
  row.append(lab, input, output, help);
  return { element: row, input, set: (v) => ((input.value = v), show()) };
}

/** Three labelled sliders (red, green, blue) for a vec3 manifest parameter. */
export function vectorControl(name, value, onInput) {
  const p = params[name];
  const group = document.createElement("fieldset");
  group.className = "control vector";
  const legend = document.createElement("legend");
  legend.textContent = `${name.replace(/_/g, " ")} (${p.unit})`;
  legend.title = p.meaning;
  group.append(legend);
  const current = [...value];
  const inputs = ["red", "green", "blue"].map((channel, i) => {
    const id = `${name}-${channel}-${(counter += 1)}`;
    const label = Object.assign(document.createElement("label"), { htmlFor: id, textContent: channel });
    const input = Object.assign(document.createElement("input"), {
      type: "range",
      id,
      name: `${name}.${channel}`,
      min: p.min,
      max: p.max,
      step: p.step,
      value: value[i],
    });
    const output = document.createElement("output");
    output.textContent = input.value;
    input.addEventListener("input", () => {
      current[i] = parseFloat(input.value);
      output.textContent = input.value;
      onInput(name, [...current]);
    });
    const row = Object.assign(document.createElement("div"), { className: "channel" });
    row.append(label, input, output);
    group.append(row);
    return { input, output };
  });
  const help = Object.assign(document.createElement("span"), { className: "help", textContent: p.meaning });
  group.append(help);
  return {
    element: group,
    set: (v) =>
      v.forEach((x, i) => {
        current[i] = x;
        inputs[i].input.value = x;
        inputs[i].output.textContent = String(x);
      }),
  };
}

/** A button that toggles between pressed and not; onToggle(pressed) after each click. */
export function toggleButton(label, onToggle, initial = false) {
  const button = Object.assign(document.createElement("button"), { type: "button", textContent: label });
  let pressed = initial;
  button.setAttribute("aria-pressed", String(initial));
  button.addEventListener("click", () => {
    pressed = !pressed;
    button.setAttribute("aria-pressed", String(pressed));
    onToggle(pressed);
  });
  return button;
}

/** A folded group of controls, "More settings": {element, body}; append controls to body. */
export function foldedGroup(summary = "More settings") {
  const element = document.createElement("details");
  element.append(Object.assign(document.createElement("summary"), { textContent: summary }));
  const body = Object.assign(document.createElement("div"), { className: "more" });
  element.append(body);
  return { element, body };
}

/** A labelled select of presets ({label}); onPick(preset) when one is chosen. */
/** A select of looks; it names the preset picked only until a control of `form` changes
 *  one of its values, then says "choose a look" again (it would name settings no longer shown). */
export function presetControl(id, presets, onPick, form) {
  const select = Object.assign(document.createElement("select"), { id });
  select.add(new Option("choose a look", ""));
  presets.forEach((preset, i) => select.add(new Option(preset.label, String(i))));
  select.addEventListener("change", () => {
    if (select.value !== "") onPick(presets[+select.value]);
  });
  form.addEventListener("input", (event) => {
    if (event.target !== select) select.value = "";
  });
  const row = Object.assign(document.createElement("div"), { className: "control" });
  row.append(Object.assign(document.createElement("label"), { htmlFor: id, textContent: "preset" }), select);
  return row;
}

/** A labelled <select> of `names` (shown by `label`), `chosen` selected: {row, select}. */
export function labelledSelect(id, text, names, chosen, label = (name) => name) {
  const select = Object.assign(document.createElement("select"), { id });
  for (const name of names) select.add(new Option(label(name), name));
  select.value = chosen;
  const row = document.createElement("div");
  row.className = "control";
  row.append(Object.assign(document.createElement("label"), { htmlFor: id, textContent: text }), select);
  return { row, select };
}

/** A fieldset of radio buttons under `legend`, one per value (shown by `label`), `chosen`
 * checked, `picked(value)` when another is. */
export function radioGroup(legend, name, values, chosen, label, picked) {
  const group = document.createElement("fieldset");
  group.append(Object.assign(document.createElement("legend"), { textContent: legend }));
  for (const value of values) {
    const row = document.createElement("label");
    const radio = Object.assign(document.createElement("input"), {
      type: "radio",
      name,
      value,
      checked: value === chosen,
    });
    radio.addEventListener("change", () => picked(value));
    row.append(radio, ` ${label(value)}`);
    group.append(row);
  }
  return group;
}
