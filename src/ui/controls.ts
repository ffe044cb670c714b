import { formatNumber } from '../core/format';
import type { Scope } from '../render/scope';
import { renderTex } from './tex';

/**
 * Small form controls shared by every widget. Each is a native element (keyboard and screen-reader
 * behaviour for free), created inside `host` and removed with the scope. Labels may contain TeX between
 * `$…$`; text is never parsed as HTML.
 */

export interface Checkbox {
  readonly input: HTMLInputElement;
  set(v: boolean): void;
}

/** A labelled checkbox; `label` may contain TeX between $…$. */
export function checkbox(scope: Scope, host: HTMLElement, label: string, value: boolean, onChange: (value: boolean) => void): Checkbox {
  const wrap = scope.element(host, 'label', 'ib-check');
  const input = document.createElement('input');
  input.type = 'checkbox';
  input.checked = value;
  input.addEventListener('change', () => onChange(input.checked));
  const text = document.createElement('span');
  appendRichText(text, label);
  wrap.append(input, text);
  return {
    input,
    set(v) {
      if (input.checked !== v) input.checked = v;
    },
  };
}

/**
 * A button whose accessible name contains its visible text (WCAG 2.5.3: a speech user says what they see).
 * `description`, the longer sentence of what it does, is its name when it contains the text's words in
 * order ("+ sphere": "Add a sphere"), and when the text has no letter to say (|◀); otherwise the text names
 * the button and the sentence is its tooltip and accessible description (`title`). Arrows and other symbols
 * at either end of the text (⇤ Start, Next ▶) are drawn but not spoken.
 */
export function button(scope: Scope, host: HTMLElement, text: string, onClick: () => void, description?: string): HTMLButtonElement {
  const b = scope.element(host, 'button', 'ib-button');
  b.type = 'button';
  appendButtonText(b, text);
  // (An empty text is filled in later by the caller, with setRichText: a description.)
  if (description && text && (nameContains(description, text) || !/\p{L}/u.test(text))) b.setAttribute('aria-label', description);
  else if (description) b.title = description;
  b.addEventListener('click', onClick);
  return b;
}

/** The words (letters and digits) of a text, lower case, without parenthesised asides; TeX spans are not words. */
function words(text: string): string[] {
  return text
    .normalize('NFKD')
    .toLowerCase()
    .replace(/\$[^$]*\$/g, ' \u0000 ')
    .replace(/\([^()]*\)/g, ' ')
    .split(/[^\p{L}\p{N}\u0000]+/u)
    .filter(Boolean);
}

/**
 * Whether `name` contains the visible words of `text` in order, as one run (how WCAG 2.5.3 "label in name"
 * is checked); text with TeX never matches (its glyphs are not its source).
 */
export function nameContains(name: string, text: string): boolean {
  const t = words(text);
  if (t.length === 0 || t.includes('\u0000')) return false;
  const n = words(name);
  for (let i = 0; i + t.length <= n.length; i++) if (t.every((w, j) => n[i + j] === w)) return true;
  return false;
}

/** Symbols at the ends of a button's text (arrows, pause bars): decoration, hidden from assistive technology. */
const END_SYMBOLS = /^([\u2190-\u21ff\u2500-\u27bf\u2b00-\u2bff|]+\s*)?(.*?)(\s*[\u2190-\u21ff\u2500-\u27bf\u2b00-\u2bff|]+)?$/s;

/** A button's text with its end symbols aria-hidden (rich text otherwise, as appendRichText). */
export function appendButtonText(host: HTMLElement, text: string): void {
  const m = END_SYMBOLS.exec(text);
  if (!m || (!m[1] && !m[3]) || !m[2].trim()) {
    appendRichText(host, text);
    return;
  }
  const symbol = (s: string) => {
    const span = document.createElement('span');
    span.setAttribute('aria-hidden', 'true');
    span.textContent = s;
    host.appendChild(span);
  };
  if (m[1]) symbol(m[1]);
  appendRichText(host, m[2]);
  if (m[3]) symbol(m[3]);
}

export interface ChoiceOption<V extends string> {
  readonly value: V;
  /** Shown text; `$…$` is TeX. */
  readonly label: string;
}

export interface ChoiceControl<V extends string> {
  readonly element: HTMLElement;
  set(v: V): void;
}

/**
 * One of a few values as a row of radio buttons (a segmented control): every option visible at once,
 * which suits a projector better than a drop-down. Arrow keys move within the group (native radios).
 */
export function choice<V extends string>(
  scope: Scope,
  host: HTMLElement,
  legend: string,
  options: readonly ChoiceOption<V>[],
  value: V,
  onChange: (value: V) => void,
): ChoiceControl<V> {
  const set = scope.element(host, 'fieldset', 'ib-choice');
  const lg = document.createElement('legend');
  appendRichText(lg, legend);
  set.appendChild(lg);
  const name = `ib-choice-${CHOICE_IDS++}`;
  const inputs: HTMLInputElement[] = [];
  for (const o of options) {
    const label = document.createElement('label');
    const input = document.createElement('input');
    input.type = 'radio';
    input.name = name;
    input.value = o.value;
    input.checked = o.value === value;
    input.addEventListener('change', () => {
      if (input.checked) onChange(o.value);
    });
    const text = document.createElement('span');
    appendRichText(text, o.label);
    label.append(input, text);
    set.appendChild(label);
    inputs.push(input);
  }
  return {
    element: set,
    set(v) {
      for (const i of inputs) if (i.checked !== (i.value === v)) i.checked = i.value === v;
    },
  };
}

let CHOICE_IDS = 0;

export interface NumberFieldOptions {
  /** TeX of the name shown before the field. */
  readonly tex: string;
  /** Accessible name. */
  readonly label: string;
  readonly min?: number;
  readonly max?: number;
  readonly step?: number;
  readonly digits?: number;
  readonly value: number;
  readonly onChange: (value: number) => void;
}

export interface NumberField {
  readonly input: HTMLInputElement;
  set(v: number): void;
}

/**
 * A number typed by hand. Out-of-range or malformed text is refused with a message beside the field and
 * the last good value stays (never NaN into the state).
 */
export function numberField(scope: Scope, host: HTMLElement, o: NumberFieldOptions): NumberField {
  const wrap = scope.element(host, 'label', 'ib-number');
  const name = document.createElement('span');
  name.className = 'ib-number-name';
  renderTex(name, o.tex);
  const input = document.createElement('input');
  input.type = 'number';
  input.inputMode = 'decimal';
  if (o.min !== undefined) input.min = String(o.min);
  if (o.max !== undefined) input.max = String(o.max);
  input.step = String(o.step ?? 'any');
  input.setAttribute('aria-label', o.label);
  const digits = o.digits ?? 2;
  const show = (v: number) => String(Number(v.toFixed(digits)));
  input.value = show(o.value);
  const error = document.createElement('span');
  error.className = 'ib-field-error';
  error.setAttribute('role', 'status');
  wrap.append(name, input, error);
  let last = o.value;
  input.addEventListener('change', () => {
    const v = Number(input.value);
    const ok = input.value.trim() !== '' && Number.isFinite(v) && (o.min === undefined || v >= o.min) && (o.max === undefined || v <= o.max);
    if (!ok) {
      error.textContent = `Enter a number${o.min !== undefined && o.max !== undefined ? ` from ${formatNumber(o.min, digits, '')} to ${formatNumber(o.max, digits, '')}` : ''}.`;
      input.setAttribute('aria-invalid', 'true');
      input.value = show(last);
      return;
    }
    error.textContent = '';
    input.removeAttribute('aria-invalid');
    last = v;
    o.onChange(v);
  });
  return {
    input,
    set(v) {
      last = v;
      if (document.activeElement === input) return; // do not overwrite what is being typed
      const text = show(v);
      if (input.value !== text) input.value = text;
    },
  };
}

/** Show or hide an element, touching the DOM only on a change (a `hidden` set again still invalidates style). */
export function setHidden(el: HTMLElement, hidden: boolean): void {
  if (el.hidden !== hidden) el.hidden = hidden;
}

/** Append text where $…$ spans are typeset as TeX (no HTML parsing). */
export function appendRichText(host: HTMLElement, text: string): void {
  const parts = text.split('$');
  parts.forEach((part, i) => {
    if (!part) return;
    if (i % 2 === 0) host.appendChild(document.createTextNode(part));
    else {
      const span = document.createElement('span');
      renderTex(span, part);
      host.appendChild(span);
    }
  });
}

/** Replace an element's content with rich text, only when the text differs from what it shows. */
export function setRichText(host: HTMLElement, text: string): void {
  if (host.dataset.rich === text) return;
  host.dataset.rich = text;
  host.replaceChildren();
  appendRichText(host, text);
}
