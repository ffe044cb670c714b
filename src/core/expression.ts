/**
 * A small, safe expression language for curves typed by students, "x(t) = cos(t)": our own tokenizer
 * and recursive-descent parser to an AST, then a tree of closures to evaluate it. Never `eval` or
 * `Function`, and no name is ever looked up on a JavaScript object: names are matched against a fixed
 * table (`constructor`, `__proto__` or `toString` are simply unknown names).
 *
 * The language:
 * - numbers: `2`, `0.5`, `.5`, `1e-3` (finite; `1e400` is refused)
 * - the variable `t` (or the names a caller allows), the constant `pi` (also `π`)
 * - `+ -` (also `−`), `* /` (also `×`, `·`, `÷`), `^` (also `**`, right-associative: 2^3^2 = 2^9),
 *   unary minus and plus (−t^2 = −(t²); 2^−t is allowed), parentheses
 * - functions, always with parentheses: sin, cos, tan, sqrt, exp, abs, ln (natural logarithm)
 * - implicit multiplication before a name or a parenthesis: `2t`, `2pi`, `3sin(t)`, `t(1 − t)`,
 *   `(t + 1)(t − 1)` — with the precedence of `*` (so `1/2t` is ½·t, as `1/2*t` is)
 *
 * Limits keep hostile input harmless: at most MAX_LENGTH characters and MAX_DEPTH levels of nesting
 * (parentheses, unary signs, powers), checked before the recursion could grow the stack. Errors carry
 * a code (for translated messages), the position (0-based character index), the length of the offending
 * text and an English message.
 */

export const EXPRESSION_LIMITS = { maxLength: 500, maxDepth: 64 } as const;

export type FunctionName = 'sin' | 'cos' | 'tan' | 'sqrt' | 'exp' | 'abs' | 'ln';

export type ExprNode =
  | { readonly kind: 'number'; readonly value: number; readonly text: string }
  | { readonly kind: 'variable'; readonly name: string }
  | { readonly kind: 'constant'; readonly name: 'pi'; readonly value: number }
  | { readonly kind: 'unary'; readonly op: '-' | '+'; readonly arg: ExprNode }
  | { readonly kind: 'binary'; readonly op: '+' | '-' | '*' | '/' | '^'; readonly left: ExprNode; readonly right: ExprNode; readonly implicit?: boolean }
  | { readonly kind: 'call'; readonly fn: FunctionName; readonly arg: ExprNode };

export type ExpressionErrorCode =
  | 'empty'
  | 'too-long'
  | 'too-deep'
  | 'unexpected-character'
  | 'number-too-large'
  | 'bad-number'
  | 'unknown-name'
  | 'variable-not-allowed'
  | 'needs-parentheses'
  | 'expected-operand'
  | 'expected-close'
  | 'unexpected-close'
  | 'unexpected-token';

export interface ExpressionError {
  readonly code: ExpressionErrorCode;
  /** 0-based index of the first offending character (the end of the text for a missing piece). */
  readonly position: number;
  /** Number of offending characters (≥ 1, or 0 at the end of the text). */
  readonly length: number;
  /** The offending text (a name, a character), when there is one. */
  readonly found: string;
  /** English, for developers and tests; widgets translate `code`. */
  readonly message: string;
}

export type ParsedExpression =
  | {
      readonly ok: true;
      readonly ast: ExprNode;
      /** The value at t (NaN where it is not a real number, e.g. sqrt(−1); ±Infinity on overflow). */
      readonly evaluate: (t: number) => number;
      /** Whether the expression mentions a variable. */
      readonly usesVariable: boolean;
    }
  | { readonly ok: false; readonly error: ExpressionError };

export interface ParseOptions {
  /** The variable's name (default 't'); null for a constant, such as the end of an interval. */
  readonly variable?: string | null;
}

const FUNCTIONS: ReadonlyMap<string, FunctionName> = new Map<string, FunctionName>([
  ['sin', 'sin'],
  ['cos', 'cos'],
  ['tan', 'tan'],
  ['sqrt', 'sqrt'],
  ['exp', 'exp'],
  ['abs', 'abs'],
  ['ln', 'ln'],
]);

const CONSTANTS: ReadonlyMap<string, number> = new Map([['pi', Math.PI]]);

/** The names the language knows, for messages ("known: t, pi, sin, …"). */
export function knownNames(variable: string | null = 't'): string[] {
  return [...(variable === null ? [] : [variable]), ...CONSTANTS.keys(), ...FUNCTIONS.keys()];
}

type TokenKind = 'number' | 'name' | 'op' | '(' | ')' | 'end';
interface Token {
  readonly kind: TokenKind;
  readonly text: string;
  readonly start: number;
  readonly end: number;
  /** Operators normalised to + - * / ^. */
  readonly op?: '+' | '-' | '*' | '/' | '^';
}

class Failure {
  constructor(readonly error: ExpressionError) {}
}

function fail(code: ExpressionErrorCode, position: number, length: number, found: string, message: string): never {
  throw new Failure({ code, position, length, found, message });
}

const OPERATORS: ReadonlyMap<string, '+' | '-' | '*' | '/' | '^'> = new Map<string, '+' | '-' | '*' | '/' | '^'>([
  ['+', '+'],
  ['-', '-'],
  ['\u2212', '-'],
  ['*', '*'],
  ['\u00d7', '*'],
  ['\u00b7', '*'],
  ['\u22c5', '*'],
  ['/', '/'],
  ['\u00f7', '/'],
  ['^', '^'],
]);

function isDigit(c: string): boolean {
  return c >= '0' && c <= '9';
}

function isNameStart(c: string): boolean {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c === '_';
}

function tokenize(text: string): Token[] {
  const tokens: Token[] = [];
  let i = 0;
  const n = text.length;
  while (i < n) {
    const c = text[i];
    if (c === ' ' || c === '\t' || c === '\n' || c === '\r' || c === '\u00a0') {
      i++;
      continue;
    }
    const start = i;
    if (isDigit(c) || (c === '.' && i + 1 < n && isDigit(text[i + 1]))) {
      while (i < n && isDigit(text[i])) i++;
      if (text[i] === '.') {
        i++;
        while (i < n && isDigit(text[i])) i++;
      }
      // An exponent only when digits follow: "2e" is 2 followed by the (unknown) name e.
      if ((text[i] === 'e' || text[i] === 'E') && (isDigit(text[i + 1] ?? '') || ((text[i + 1] === '+' || text[i + 1] === '-') && isDigit(text[i + 2] ?? '')))) {
        i += text[i + 1] === '+' || text[i + 1] === '-' ? 2 : 1;
        while (i < n && isDigit(text[i])) i++;
      }
      if (text[i] === '.') fail('bad-number', start, i + 1 - start, text.slice(start, i + 1), `malformed number “${text.slice(start, i + 1)}” at ${start + 1}`);
      tokens.push({ kind: 'number', text: text.slice(start, i), start, end: i });
      continue;
    }
    if (isNameStart(c)) {
      while (i < n && (isNameStart(text[i]) || isDigit(text[i]))) i++;
      tokens.push({ kind: 'name', text: text.slice(start, i), start, end: i });
      continue;
    }
    if (c === '\u03c0') {
      tokens.push({ kind: 'name', text: 'pi', start, end: i + 1 });
      i++;
      continue;
    }
    if (c === '*' && text[i + 1] === '*') {
      tokens.push({ kind: 'op', text: '**', start, end: i + 2, op: '^' });
      i += 2;
      continue;
    }
    const op = OPERATORS.get(c);
    if (op) {
      tokens.push({ kind: 'op', text: c, start, end: i + 1, op });
      i++;
      continue;
    }
    if (c === '(' || c === ')') {
      tokens.push({ kind: c, text: c, start, end: i + 1 });
      i++;
      continue;
    }
    // Anything else — '.', '[', ',', '=', quotes, letters outside ASCII — is not part of the language.
    const cp = text.codePointAt(i) ?? 0;
    const ch = String.fromCodePoint(cp);
    fail('unexpected-character', start, ch.length, ch, `unexpected character “${ch}” at ${start + 1}`);
  }
  tokens.push({ kind: 'end', text: '', start: n, end: n });
  return tokens;
}

class Parser {
  private pos = 0;
  private depth = 0;
  usesVariable = false;

  constructor(
    private readonly tokens: readonly Token[],
    private readonly variable: string | null,
  ) {}

  private get token(): Token {
    return this.tokens[this.pos];
  }

  private enter(at: Token): void {
    if (++this.depth > EXPRESSION_LIMITS.maxDepth) {
      fail('too-deep', at.start, Math.max(at.end - at.start, 1), at.text, `nested more than ${EXPRESSION_LIMITS.maxDepth} levels deep (at ${at.start + 1})`);
    }
  }

  parse(): ExprNode {
    const node = this.expression();
    const tok = this.token;
    if (tok.kind !== 'end') {
      if (tok.kind === ')') fail('unexpected-close', tok.start, 1, ')', `“)” at ${tok.start + 1} has no matching “(”`);
      fail('unexpected-token', tok.start, tok.end - tok.start, tok.text, `unexpected “${tok.text}” at ${tok.start + 1}: an operator is missing`);
    }
    return node;
  }

  /** expression := term (('+' | '-') term)* */
  private expression(): ExprNode {
    let left = this.term();
    for (;;) {
      const tok = this.token;
      if (tok.kind !== 'op' || (tok.op !== '+' && tok.op !== '-')) return left;
      this.pos++;
      left = { kind: 'binary', op: tok.op, left, right: this.term() };
    }
  }

  /** term := unary (('*' | '/') unary | implicit unary)*, implicit when a name or '(' follows */
  private term(): ExprNode {
    let left = this.unary();
    for (;;) {
      const tok = this.token;
      if (tok.kind === 'op' && (tok.op === '*' || tok.op === '/')) {
        this.pos++;
        left = { kind: 'binary', op: tok.op, left, right: this.unary() };
      } else if (tok.kind === 'name' || tok.kind === '(') {
        left = { kind: 'binary', op: '*', left, right: this.power(), implicit: true };
      } else return left;
    }
  }

  /** unary := ('-' | '+') unary | power */
  private unary(): ExprNode {
    const tok = this.token;
    if (tok.kind === 'op' && (tok.op === '-' || tok.op === '+')) {
      this.enter(tok);
      this.pos++;
      const arg = this.unary();
      this.depth--;
      return { kind: 'unary', op: tok.op, arg };
    }
    return this.power();
  }

  /** power := primary ('^' unary)? — right-associative through unary → power. */
  private power(): ExprNode {
    const base = this.primary();
    const tok = this.token;
    if (tok.kind === 'op' && tok.op === '^') {
      this.enter(tok);
      this.pos++;
      const exponent = this.unary();
      this.depth--;
      return { kind: 'binary', op: '^', left: base, right: exponent };
    }
    return base;
  }

  /** primary := number | variable | constant | function '(' expression ')' | '(' expression ')' */
  private primary(): ExprNode {
    const tok = this.token;
    switch (tok.kind) {
      case 'number': {
        this.pos++;
        const value = Number(tok.text);
        if (!Number.isFinite(value)) fail('number-too-large', tok.start, tok.end - tok.start, tok.text, `the number at ${tok.start + 1} is too large`);
        return { kind: 'number', value, text: tok.text };
      }
      case 'name':
        return this.name(tok);
      case '(': {
        this.enter(tok);
        this.pos++;
        const inner = this.expression();
        this.close(tok);
        this.depth--;
        return inner;
      }
      case ')':
        return fail('expected-operand', tok.start, 1, ')', `a number, t or “(” is missing before “)” at ${tok.start + 1}`);
      case 'end':
        return fail('expected-operand', tok.start, 0, '', 'the expression ends too early: a number, t or “(” is missing');
      default:
        return fail('expected-operand', tok.start, tok.end - tok.start, tok.text, `a number, t or “(” is missing before “${tok.text}” at ${tok.start + 1}`);
    }
  }

  private close(open: Token): void {
    const tok = this.token;
    if (tok.kind !== ')') {
      if (tok.kind === 'end') fail('expected-close', tok.start, 0, '', `“(” at ${open.start + 1} is not closed`);
      fail('expected-close', tok.start, tok.end - tok.start, tok.text, `“)” expected at ${tok.start + 1} (to close “(” at ${open.start + 1})`);
    }
    this.pos++;
  }

  private name(tok: Token): ExprNode {
    const name = tok.text;
    const fn = FUNCTIONS.get(name);
    if (fn !== undefined) {
      const next = this.tokens[this.pos + 1];
      if (next.kind !== '(') fail('needs-parentheses', tok.start, name.length, name, `${name} needs parentheses: ${name}(…) (at ${tok.start + 1})`);
      this.enter(next);
      this.pos += 2;
      const arg = this.expression();
      this.close(next);
      this.depth--;
      return { kind: 'call', fn, arg };
    }
    this.pos++;
    const constant = CONSTANTS.get(name);
    if (constant !== undefined) return { kind: 'constant', name: 'pi', value: constant };
    if (name === this.variable) {
      this.usesVariable = true;
      return { kind: 'variable', name };
    }
    if (this.variable === null && name === 't') fail('variable-not-allowed', tok.start, name.length, name, `t is not allowed here (at ${tok.start + 1}): the value must be a constant`);
    fail('unknown-name', tok.start, name.length, name, `unknown name “${name}” at ${tok.start + 1} (known: ${knownNames(this.variable).join(', ')})`);
  }
}

/** Parse and compile an expression; never throws for any string input. */
export function parseExpression(text: string, options: ParseOptions = {}): ParsedExpression {
  const variable = options.variable === undefined ? 't' : options.variable;
  if (typeof text !== 'string') throw new RangeError(`text must be a string, got ${typeof text}`);
  if (text.length > EXPRESSION_LIMITS.maxLength) {
    const at = EXPRESSION_LIMITS.maxLength;
    return { ok: false, error: { code: 'too-long', position: at, length: text.length - at, found: '', message: `longer than ${EXPRESSION_LIMITS.maxLength} characters (${text.length})` } };
  }
  if (text.trim() === '') return { ok: false, error: { code: 'empty', position: 0, length: 0, found: '', message: 'the expression is empty' } };
  try {
    const parser = new Parser(tokenize(text), variable);
    const ast = parser.parse();
    return { ok: true, ast, evaluate: compile(ast), usesVariable: parser.usesVariable };
  } catch (e) {
    if (e instanceof Failure) return { ok: false, error: e.error };
    throw e;
  }
}

type Fn = (t: number) => number;

function fnOf(name: FunctionName): (x: number) => number {
  switch (name) {
    case 'sin':
      return Math.sin;
    case 'cos':
      return Math.cos;
    case 'tan':
      return Math.tan;
    case 'sqrt':
      return Math.sqrt;
    case 'exp':
      return Math.exp;
    case 'abs':
      return Math.abs;
    case 'ln':
      return Math.log;
  }
}

/** A closure per node; the variable is the closure's argument. */
function compile(node: ExprNode): Fn {
  switch (node.kind) {
    case 'number':
    case 'constant': {
      const v = node.value;
      return () => v;
    }
    case 'variable':
      return (t) => t;
    case 'unary': {
      const a = compile(node.arg);
      return node.op === '-' ? (t) => -a(t) : a;
    }
    case 'call': {
      const a = compile(node.arg);
      const f = fnOf(node.fn);
      return (t) => f(a(t));
    }
    case 'binary': {
      const l = compile(node.left);
      const r = compile(node.right);
      switch (node.op) {
        case '+':
          return (t) => l(t) + r(t);
        case '-':
          return (t) => l(t) - r(t);
        case '*':
          return (t) => l(t) * r(t);
        case '/':
          return (t) => l(t) / r(t);
        case '^':
          return (t) => Math.pow(l(t), r(t));
      }
    }
  }
}

/** How tightly each form binds in TeX (a fraction needs no parentheses as a factor, only as a base). */
const PRECEDENCE = { '+': 1, '-': 1, '*': 2, '/': 4, unary: 3, '^': 4, atom: 5 } as const;

function precedenceOf(node: ExprNode): number {
  switch (node.kind) {
    case 'binary':
      return PRECEDENCE[node.op];
    case 'unary':
      return PRECEDENCE.unary;
    default:
      return PRECEDENCE.atom;
  }
}

const TEX_FUNCTIONS: Readonly<Record<FunctionName, string>> = { sin: '\\sin', cos: '\\cos', tan: '\\tan', sqrt: '', exp: '\\exp', abs: '', ln: '\\ln' };

/**
 * TeX of the expression as the parser read it (so a student sees how “1/2t” or “−t^2” was grouped):
 * fractions for ÷, powers as superscripts, juxtaposition for a number times a name, · otherwise.
 */
export function expressionToTex(node: ExprNode): string {
  const wrap = (child: ExprNode, min: number) => (precedenceOf(child) < min ? `\\left(${expressionToTex(child)}\\right)` : expressionToTex(child));
  switch (node.kind) {
    case 'number':
      return node.text.replace(/^\./, '0.').replace(/e([+-]?)(\d+)$/i, (_, s: string, d: string) => `\\cdot 10^{${s === '-' ? '-' : ''}${d}}`);
    case 'constant':
      return '\\pi';
    case 'variable':
      return node.name;
    case 'unary':
      return `${node.op}${wrap(node.arg, PRECEDENCE.unary)}`;
    case 'call':
      if (node.fn === 'sqrt') return `\\sqrt{${expressionToTex(node.arg)}}`;
      if (node.fn === 'abs') return `\\left|${expressionToTex(node.arg)}\\right|`;
      return `${TEX_FUNCTIONS[node.fn]}\\left(${expressionToTex(node.arg)}\\right)`;
    case 'binary':
      switch (node.op) {
        case '+':
          return `${wrap(node.left, 1)} + ${wrap(node.right, 1)}`;
        case '-':
          return `${wrap(node.left, 1)} - ${wrap(node.right, 2)}`;
        case '/':
          return `\\frac{${expressionToTex(node.left)}}{${expressionToTex(node.right)}}`;
        case '^':
          // The base is grouped when it is not an atom; the exponent is a superscript group.
          return `{${wrap(node.left, PRECEDENCE.atom)}}^{${expressionToTex(node.right)}}`;
        case '*': {
          const right = wrap(node.right, 3);
          const left = wrap(node.left, 2);
          // "2t", "2 sin(t)", "3π": a number before a letter is written side by side, as in print.
          const juxtapose = node.left.kind === 'number' && /^(\\[a-zA-Z]|[a-zA-Z]|\{[a-zA-Z\\])/.test(right);
          return juxtapose ? `${left}\\,${right}` : `${left} \\cdot ${right}`;
        }
      }
  }
}
