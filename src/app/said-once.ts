/**
 * Each chapter's introduction is said once on the lecture page: a widget's intro under its chapter's slide
 * text leaves out the sentences the chapter (or an earlier intro in it) has just said. Sentences are compared
 * by their words, so the slide's wording and the intro's may differ in punctuation and a few words.
 */

/** Sentences of a text with `$…$` TeX: split after . ! ? outside TeX when a capital, a `$` or a bracket follows. */
export function sentences(text: string): string[] {
  const out: string[] = [];
  let inTex = false;
  let start = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (c === '\\') {
      i++;
      continue;
    }
    if (c === '$') inTex = !inTex;
    else if (!inTex && (c === '.' || c === '!' || c === '?') && /\s/.test(text[i + 1] ?? '')) {
      let j = i + 1;
      while (j < text.length && /\s/.test(text[j])) j++;
      if (j < text.length && /[\p{Lu}$(“„"]/u.test(text[j])) {
        out.push(text.slice(start, i + 1).trim());
        start = j;
        i = j - 1;
      }
    }
  }
  const last = text.slice(start).trim();
  if (last) out.push(last);
  return out;
}

/** The words of a sentence that carry its meaning (letters only, lower case, at least three letters; TeX dropped). */
function words(sentence: string): Set<string> {
  const plain = sentence.replace(/\$[^$]*\$/g, ' ').toLowerCase();
  return new Set(plain.match(/\p{L}{3,}/gu) ?? []);
}

/** Whether `sentence` says little more than `before`: at least `threshold` of its words and all its formulas are in `before`. */
export function saysAgain(sentence: string, before: string, threshold = 0.7): boolean {
  const mine = words(sentence);
  if (mine.size < 4) return sentence.trim() === before.trim();
  // A formula the earlier text does not show is news, whatever the words around it.
  const squash = (t: string) => t.replace(/\s+/g, '');
  const shown = squash(before);
  if ((sentence.match(/\$[^$]*\$/g) ?? []).some((tex) => !shown.includes(squash(tex)))) return false;
  const theirs = words(before);
  let shared = 0;
  for (const w of mine) if (theirs.has(w)) shared++;
  return shared / mine.size >= threshold;
}

/** `intro` without the sentences `said` already says (the chapter's paragraphs, earlier intros). */
export function saidOnce(intro: string, said: readonly string[]): string {
  const before = said.flatMap(sentences);
  return sentences(intro)
    .filter((s) => !before.some((b) => saysAgain(s, b)))
    .join(' ');
}
