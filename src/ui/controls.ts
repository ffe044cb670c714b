import { renderTex } from './tex';

/** A labelled checkbox; `label` may contain TeX between $…$. */
export function checkbox(host: HTMLElement, label: string, value: boolean, onChange: (value: boolean) => void): { set(v: boolean): void; dispose(): void } {
  const wrap = document.createElement('label');
  wrap.className = 'ib-check';
  const input = document.createElement('input');
  input.type = 'checkbox';
  input.checked = value;
  input.addEventListener('change', () => onChange(input.checked));
  const text = document.createElement('span');
  appendRichText(text, label);
  wrap.append(input, text);
  host.appendChild(wrap);
  return {
    set(v) {
      input.checked = v;
    },
    dispose() {
      wrap.remove();
    },
  };
}

export function button(host: HTMLElement, text: string, onClick: () => void, ariaLabel?: string): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = 'ib-button';
  b.textContent = text;
  if (ariaLabel) b.setAttribute('aria-label', ariaLabel);
  b.addEventListener('click', onClick);
  host.appendChild(b);
  return b;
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

/** A plain element with a class, appended to a host. */
export function div(host: HTMLElement, className: string, tag: keyof HTMLElementTagNameMap = 'div'): HTMLElement {
  const e = document.createElement(tag);
  e.className = className;
  host.appendChild(e);
  return e;
}
