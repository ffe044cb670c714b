import './widget-bar.css';
import type { Stage } from '../render/stage';
import type { View } from '../render/view';

/**
 * Handout exports of a widget's figure (its first view; SVG: its first 2D view): "Export PNG" at 2× the
 * view's CSS size, "Export SVG" as vector paths. The DOM text over the view (axis ticks, point labels) is
 * added as plain text at its place, so the picture is labelled like the screen (KaTeX glyphs become text).
 */
export const EXPORT_SCALE = 2;

interface OverlayText {
  readonly text: string;
  /** Top-left corner and height of the text's box, CSS px from the view's top-left. */
  readonly x: number;
  readonly y: number;
  readonly height: number;
  readonly color: string;
  readonly fontSize: number;
  readonly fontStyle: string;
  readonly fontWeight: string;
}

/** The ticks and labels shown over a view, as text boxes relative to the view. */
function overlayTexts(view: View): OverlayText[] {
  const origin = view.element.getBoundingClientRect();
  const out: OverlayText[] = [];
  for (const el of view.overlay.querySelectorAll<HTMLElement>('.ib-tick, .ib-label')) {
    if (el.closest('[hidden]') || el.offsetParent === null) continue;
    // KaTeX: the visible glyphs' text, not the MathML copy for screen readers.
    const source = el.querySelector('.katex-html') ?? el;
    const text = (source.textContent ?? '').replace(/\s+/g, ' ').trim();
    if (!text) continue;
    const r = el.getBoundingClientRect();
    if (r.right < origin.left || r.left > origin.right || r.bottom < origin.top || r.top > origin.bottom) continue;
    const style = getComputedStyle(el);
    out.push({
      text,
      x: r.left - origin.left,
      y: r.top - origin.top,
      height: r.height,
      color: style.color,
      fontSize: parseFloat(style.fontSize) || 12,
      fontStyle: el.querySelector('.mathnormal') ? 'italic' : style.fontStyle,
      fontWeight: style.fontWeight,
    });
  }
  return out;
}

const FONT = "'DejaVu Sans', Arial, sans-serif";

/** The view as a PNG at EXPORT_SCALE × its size, with its ticks and labels. */
export async function viewPng(stage: Stage, view: View): Promise<Blob> {
  const renderer = stage.renderer;
  if (!renderer) throw new Error('WebGL is not available');
  // The exporters load on first use: they are not part of what a page needs to start.
  const { renderViewPixels } = await import('../render/snapshot');
  const { width, height, data } = renderViewPixels(renderer, view, EXPORT_SCALE);
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d')!;
  ctx.putImageData(new ImageData(data, width, height), 0, 0);
  ctx.scale(EXPORT_SCALE, EXPORT_SCALE);
  ctx.textBaseline = 'middle';
  for (const t of overlayTexts(view)) {
    ctx.fillStyle = t.color;
    ctx.font = `${t.fontStyle} ${t.fontWeight} ${t.fontSize}px ${FONT}`;
    ctx.fillText(t.text, t.x, t.y + t.height / 2);
  }
  return new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('PNG encoding failed'))), 'image/png'));
}

const escapeXml = (s: string) => s.replace(/[<>&"]/g, (c) => ({ '<': '&lt;', '>': '&gt;', '&': '&amp;', '"': '&quot;' })[c]!);

/** A 2D view as a standalone SVG document, with its ticks and labels as text. */
export async function viewSvg(view: View): Promise<string> {
  const { viewToSvg } = await import('../render/snapshot');
  const texts = overlayTexts(view)
    .map((t) => `<text x="${t.x.toFixed(1)}" y="${(t.y + t.height / 2).toFixed(1)}" dominant-baseline="central" fill="${t.color}" font-family="${FONT.replace(/"/g, '')}" font-size="${t.fontSize}" font-style="${t.fontStyle}" font-weight="${t.fontWeight}">${escapeXml(t.text)}</text>`)
    .join('');
  return viewToSvg(view, `<g class="ib-svg-labels">${texts}</g>`);
}

/** Offer a file for download (the browser's usual save flow). */
export function download(name: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** The figure to export: the first view in the widget body, or the first 2D one for SVG. */
export function figureView(stage: Stage, body: HTMLElement, kind?: '2d'): View | null {
  const views = stage.viewsWithin(body);
  return (kind ? views.find((v) => v.kind === kind) : views[0]) ?? null;
}
