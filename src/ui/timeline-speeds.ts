/** The timeline's playback speeds (a widget's schema names them without loading the timeline). */
export const TIMELINE_SPEEDS = ['0.25', '0.5', '1', '2', '4'] as const;
export type TimelineSpeed = (typeof TIMELINE_SPEEDS)[number];
