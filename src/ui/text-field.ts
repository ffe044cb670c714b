import type { Scope } from '../render/scope';
import { appendRichText } from './controls';
import './text-field.css';

export interface TextFieldOptions {
  /** Rich text ($…$ is TeX) shown before the field, e.g. "$x(t) =$". */
  readonly name: string;
  /** Accessible name. */
  readonly label: string;
  readonly value: string;
  readonly maxLength: number;
  /** Width in characters. */
  readonly size?: number;
  /**
   * Called on every edit with the text typed: return null to accept it, or the message to show under the
   * field (the caller then keeps its last good value).
   */
  readonly onInput: (text: string) => string | null;
}

export interface TextField {
  readonly input: HTMLInputElement;
  readonly error: HTMLElement;
  /** Show a value set elsewhere (a preset, the URL) and clear the error; not while the field is being typed in. */
  set(text: string): void;
  /** Show (or with null clear) a message under the field without changing its text. */
  setError(message: string | null): void;
}

/**
 * A one-line text field with its error underneath (a typed formula). The field never changes the state
 * itself: `onInput` checks the text and applies it when it is good; a bad text stays in the field, marked
 * invalid, with the message under it, and the last good value stays in force.
 */
export function textField(scope: Scope, host: HTMLElement, o: TextFieldOptions): TextField {
  const wrap = scope.element(host, 'div', 'ib-text-field');
  const line = document.createElement('label');
  line.className = 'ib-text-field-line';
  const name = document.createElement('span');
  name.className = 'ib-text-field-name';
  appendRichText(name, o.name);
  const input = document.createElement('input');
  input.type = 'text';
  input.spellcheck = false;
  input.autocomplete = 'off';
  input.maxLength = o.maxLength;
  input.size = o.size ?? 14;
  input.value = o.value;
  input.setAttribute('aria-label', o.label);
  const error = document.createElement('span');
  error.className = 'ib-field-error ib-text-field-error';
  error.setAttribute('role', 'status');
  error.id = `ib-text-field-error-${++FIELD_IDS}`;
  input.setAttribute('aria-describedby', error.id);
  line.append(name, input);
  wrap.append(line, error);

  const setError = (message: string | null) => {
    error.textContent = message ?? '';
    if (message) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
  };
  input.addEventListener('input', () => setError(o.onInput(input.value)));
  return {
    input,
    error,
    set(text) {
      if (document.activeElement === input) return;
      if (input.value !== text) input.value = text;
      setError(null);
    },
    setError,
  };
}

let FIELD_IDS = 0;
