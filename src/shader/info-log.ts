/**
 * Shader info logs, parsed into diagnostics a student can read on their own lines.
 *
 * WebGL implementations write one message per line, e.g. ANGLE's
 *   ERROR: 0:12: 'foo' : undeclared identifier
 *   WARNING: 0:3: extension 'GL_X' is not supported
 * (severity, source-string number, line). Lines in any other shape are kept as messages
 * without a line, so nothing the compiler said is dropped.
 */
import type { SourceLine } from './compose';

export type Severity = 'error' | 'warning';

export interface Diagnostic {
  severity: Severity;
  /** Where it points in the user's files, or null when the log gave no usable line. */
  at: SourceLine | null;
  message: string;
}

const ENTRY = /^\s*(ERROR|WARNING)\s*:\s*\d+\s*:\s*(\d+)\s*:\s*(.*)$/i;

/** Parses `log`, mapping compiled-text line numbers through `lineMap` (from composeShader). */
export function parseInfoLog(log: string, lineMap: ReadonlyArray<SourceLine | null>): Diagnostic[] {
  const diagnostics: Diagnostic[] = [];
  for (const raw of log.split(/\r\n|\r|\n/)) {
    const text = raw.replace(/\0/g, '').trim();
    if (!text) continue;
    const entry = ENTRY.exec(text);
    if (!entry) {
      diagnostics.push({ severity: /warning/i.test(text) ? 'warning' : 'error', at: null, message: text });
      continue;
    }
    const compiledLine = Number(entry[2]);
    diagnostics.push({
      severity: entry[1].toUpperCase() === 'WARNING' ? 'warning' : 'error',
      at: lineMap[compiledLine - 1] ?? null,
      message: entry[3].trim(),
    });
  }
  return diagnostics;
}

/** "3 errors, 1 warning" — the editor's status line. */
export function summarise(diagnostics: readonly Diagnostic[]): string {
  const errors = diagnostics.filter((d) => d.severity === 'error').length;
  const warnings = diagnostics.length - errors;
  const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;
  return [errors && plural(errors, 'error'), warnings && plural(warnings, 'warning')].filter(Boolean).join(', ') || 'no messages';
}
