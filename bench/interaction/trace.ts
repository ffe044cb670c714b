/**
 * Where a page's main-thread time goes during a drag, from a Chrome trace (categories devtools.timeline,
 * disabled-by-default-devtools.timeline and …timeline.stack, the last for the JS stack of forced layouts).
 *
 * Times are thread (CPU) times, the events' `tdur`: wall durations also count the time the OS gave
 * the CPU to another process, which on a loaded machine is most of it, and waits (a commit blocked on
 * the compositor). The rule, so that nothing is counted twice: every complete ('X') event on the page's
 * CrRendererMain thread contributes its SELF time (its time minus that of the events nested in it) to the
 * bucket of its own name. A Layout forced inside a FunctionCall is therefore layout, not script; the FunctionCall
 * keeps only the time spent in JS. The buckets script + gc + style + layout + paint + other add up to all
 * traced main-thread time (`total`). `other` is mostly RunTask self time: task scheduling and the input
 * pipeline before the DOM event fires, the bench's own CDP calls, and events without a bucket (ParseHTML…).
 *
 * `render` and `input` are a second, overlapping cut: the INCLUSIVE time of the outermost
 * FireAnimationFrame events (requestAnimationFrame callbacks, i.e. the on-demand render, including the
 * style/layout it forces) and of the outermost pointer/mouse EventDispatch events (the move handlers).
 * Forced synchronous layouts are Layout or UpdateLayoutTree events that run while JS runs (nested in a
 * FunctionCall or another JS execution event): JS read a layout value after changing the DOM.
 */

/** The part of a Chrome trace event this file reads. */
export interface TraceEvent {
  readonly name: string;
  readonly ph: string;
  readonly pid: number;
  readonly tid: number;
  /** Start, wall duration and thread (CPU) duration, in microseconds. */
  readonly ts: number;
  readonly dur?: number;
  readonly tdur?: number;
  readonly args?: {
    readonly name?: string;
    readonly data?: TraceEventData;
    readonly beginData?: { readonly stackTrace?: readonly StackFrame[] };
  };
}

interface TraceEventData extends Partial<StackFrame> {
  readonly type?: string;
  readonly frames?: ReadonlyArray<{ readonly processId: number; readonly url: string; readonly isOutermostMainFrame?: boolean }>;
}

/** A JS location as Chrome's trace gives it (line and column 1-based). */
export interface StackFrame {
  readonly functionName: string;
  readonly url: string;
  readonly lineNumber: number;
  readonly columnNumber: number;
}

/** Per-move milliseconds of main-thread CPU time by bucket. */
export interface Breakdown {
  readonly total: number;
  readonly script: number;
  readonly gc: number;
  readonly style: number;
  readonly layout: number;
  readonly paint: number;
  readonly other: number;
  readonly render: number;
  readonly input: number;
  /** Forced synchronous style/layout updates per move. */
  readonly forced: number;
  /** Where they were forced: the JS frame that asked (or the JS entry point when there is no stack). */
  readonly forcedAt: ReadonlyArray<{ readonly kind: string; readonly perMove: number; readonly ms: number; readonly frame: StackFrame }>;
}

type Bucket = 'script' | 'gc' | 'style' | 'layout' | 'paint' | 'other';

const SCRIPT = new Set([
  'FunctionCall',
  'EvaluateScript',
  'EventDispatch',
  'TimerFire',
  'FireAnimationFrame',
  'FireIdleCallback',
  'RunMicrotasks',
  'V8.Execute',
  'v8.run',
  'v8.compile',
  'v8.compileModule',
  'v8.evaluateModule',
  'v8.produceCache',
  'v8.deserializeOnBackground',
]);
/** Events during which JS is on the stack (not merely an event being dispatched). */
const JS_RUNNING = new Set(['FunctionCall', 'EvaluateScript', 'RunMicrotasks', 'V8.Execute', 'v8.run', 'v8.evaluateModule']);
const STYLE = new Set(['UpdateLayoutTree', 'RecalculateStyles', 'ParseAuthorStyleSheet']);
const LAYOUT = new Set(['Layout', 'HitTest', 'IntersectionObserverController::computeIntersections']);
const PAINT = new Set([
  'PrePaint',
  'Paint',
  'PaintImage',
  'RasterTask',
  'Rasterize',
  'Layerize',
  'UpdateLayer',
  'UpdateLayerTree',
  'CompositeLayers',
  'Commit',
  'Decode Image',
  'ImageDecodeTask',
]);
const POINTER_EVENTS = /^(pointer|mouse|gotpointercapture|lostpointercapture)/;

function bucketOf(name: string): Bucket {
  if (SCRIPT.has(name)) return 'script';
  if (name === 'MinorGC' || name === 'MajorGC' || name.startsWith('V8.GC_') || name.startsWith('BlinkGC.')) return 'gc';
  if (STYLE.has(name)) return 'style';
  if (LAYOUT.has(name)) return 'layout';
  if (PAINT.has(name)) return 'paint';
  return 'other';
}

/** The renderer main thread of the page whose main frame had `urlPrefix` when tracing started. */
function pageMainThread(events: readonly TraceEvent[], urlPrefix: string): { pid: number; tid: number } {
  const started = events.find((e) => e.name === 'TracingStartedInBrowser');
  const frame = started?.args?.data?.frames?.find((f) => f.isOutermostMainFrame !== false && f.url.startsWith(urlPrefix));
  if (!frame) throw new Error(`the trace has no main frame at ${urlPrefix}`);
  const thread = events.find((e) => e.ph === 'M' && e.name === 'thread_name' && e.pid === frame.processId && e.args?.name === 'CrRendererMain');
  if (!thread) throw new Error(`the trace has no CrRendererMain thread in process ${frame.processId}`);
  return { pid: thread.pid, tid: thread.tid };
}

/** Sums the trace of a drag of `moves` pointer moves into per-move buckets (see the rule above). */
export function breakdown(events: readonly TraceEvent[], urlPrefix: string, moves: number): Breakdown {
  const { pid, tid } = pageMainThread(events, urlPrefix);
  // Parents before children: by start time, then the longer first.
  const complete = events
    .filter((e) => e.ph === 'X' && e.pid === pid && e.tid === tid && e.dur !== undefined)
    .sort((a, b) => a.ts - b.ts || b.dur! - a.dur!);

  const sums: Record<Bucket, number> = { script: 0, gc: 0, style: 0, layout: 0, paint: 0, other: 0 };
  let render = 0;
  let input = 0;
  let forcedCount = 0;
  const forcedAt = new Map<string, { kind: string; count: number; us: number; frame: StackFrame }>();
  // Open events; nesting is decided on wall-clock spans, the time summed is thread time.
  const stack: Array<{ e: TraceEvent; end: number; cpu: number; children: number }> = [];

  const close = (item: { e: TraceEvent; cpu: number; children: number }) => {
    sums[bucketOf(item.e.name)] += Math.max(0, item.cpu - item.children);
  };
  for (const e of complete) {
    while (stack.length && stack[stack.length - 1].end <= e.ts) close(stack.pop()!);
    const cpu = e.tdur ?? e.dur!;
    const parent = stack[stack.length - 1];
    if (parent) parent.children += cpu;

    const inside = (names: (n: string) => boolean) => stack.some((s) => names(s.e.name));
    if (e.name === 'FireAnimationFrame' && !inside((n) => n === 'FireAnimationFrame')) render += cpu;
    if (e.name === 'EventDispatch' && POINTER_EVENTS.test(e.args?.data?.type ?? '') && !inside((n) => n === 'EventDispatch')) input += cpu;
    if ((e.name === 'Layout' || e.name === 'UpdateLayoutTree') && inside((n) => JS_RUNNING.has(n))) {
      forcedCount++;
      // The JS that asked for it; without a stack, the innermost script entry point (a FunctionCall's data).
      const entry = [...stack].reverse().find((s) => s.e.args?.data?.url)?.e.args?.data;
      const frame = e.args?.beginData?.stackTrace?.[0] ?? (entry as StackFrame | undefined);
      if (frame) {
        const key = `${e.name} ${frame.url}:${frame.lineNumber}:${frame.columnNumber}`;
        const site = forcedAt.get(key) ?? { kind: e.name, count: 0, us: 0, frame };
        site.count++;
        site.us += cpu;
        forcedAt.set(key, site);
      }
    }
    stack.push({ e, end: e.ts + e.dur!, cpu, children: 0 });
  }
  while (stack.length) close(stack.pop()!);

  const perMove = (us: number) => us / 1000 / moves;
  const total = Object.values(sums).reduce((a, b) => a + b, 0);
  return {
    total: perMove(total),
    script: perMove(sums.script),
    gc: perMove(sums.gc),
    style: perMove(sums.style),
    layout: perMove(sums.layout),
    paint: perMove(sums.paint),
    other: perMove(sums.other),
    render: perMove(render),
    input: perMove(input),
    forced: forcedCount / moves,
    forcedAt: [...forcedAt.values()]
      .sort((a, b) => b.us - a.us)
      .map((s) => ({ kind: s.kind, perMove: s.count / moves, ms: perMove(s.us), frame: s.frame })),
  };
}
