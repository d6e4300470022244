/**
 * The fragment-shader editor: CodeMirror 6 with the lab's GLSL mode, line numbers, bracket
 * matching, undo/redo, and the compiler's diagnostics on their lines. Loaded after the first
 * frame (a dynamic import), so the lesson's cube never waits for it.
 */
import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import { bracketMatching, HighlightStyle, indentOnInput, syntaxHighlighting } from '@codemirror/language';
import { lintGutter, setDiagnostics, type Diagnostic as EditorDiagnostic } from '@codemirror/lint';
import { Compartment, EditorState } from '@codemirror/state';
import { EditorView, drawSelection, highlightActiveLine, highlightActiveLineGutter, keymap, lineNumbers } from '@codemirror/view';
import { tags } from '@lezer/highlight';
import type { Diagnostic } from '../shader/info-log';
import { glsl } from './glsl';

export interface ShaderEditorOptions {
  parent: HTMLElement;
  text: string;
  /** The file the editor holds, to place diagnostics: others (chunks) go on line 1. */
  file: string;
  /** The editor's accessible name, in the page's language. */
  label: string;
  onChange(text: string): void;
  /** Ctrl/Cmd + Enter. */
  onCompileNow(): void;
}

export interface ShaderEditor {
  readonly view: EditorView;
  text(): string;
  /** Replaces the whole text as one undoable edit. */
  replace(text: string, file: string): void;
  showDiagnostics(diagnostics: readonly Diagnostic[]): void;
  /** A new accessible name (the page changed its language). */
  setLabel(label: string): void;
  focus(): void;
}

const theme = EditorView.theme(
  {
    '&': { backgroundColor: '#15181d', color: '#e8e6e3', fontSize: '13px', height: '100%' },
    '.cm-content': { fontFamily: "ui-monospace, 'SFMono-Regular', Menlo, monospace", caretColor: '#e8e6e3' },
    '.cm-gutters': { backgroundColor: '#15181d', color: '#9aa0aa', border: 'none' },
    '.cm-activeLine': { backgroundColor: '#1d2128' },
    '.cm-activeLineGutter': { backgroundColor: '#1d2128' },
    '&.cm-focused': { outline: '3px solid #7fb2ff' },
    '.cm-scroller': { overflow: 'auto' },
  },
  { dark: true },
);

/**
 * The GLSL tokens' colours on the dark editor: each at least 6:1 against the active line's
 * background (WCAG AA asks 4.5:1), checked by axe-core in tests/e2e/a11y.spec.ts.
 */
const highlight = HighlightStyle.define([
  { tag: tags.keyword, color: '#ff9ac1' },
  { tag: tags.typeName, color: '#7fd1ff' },
  { tag: tags.modifier, color: '#d0a8ff' },
  { tag: tags.number, color: '#f0c674' },
  { tag: tags.comment, color: '#9aa5b1', fontStyle: 'italic' },
  { tag: tags.meta, color: '#8fd18f' },
  { tag: tags.standard(tags.variableName), color: '#7fe3d1' },
  { tag: [tags.variableName, tags.operator, tags.bracket, tags.punctuation], color: '#e8e6e3' },
]);

// tabindex: a contenteditable is focusable already; saying so lets checkers see that the
// scrolling editor can be reached by keyboard. It adds no second tab stop.
const contentAttributes = (label: string) => EditorView.contentAttributes.of({ 'aria-label': label, tabindex: '0' });

export function createShaderEditor(options: ShaderEditorOptions): ShaderEditor {
  let file = options.file;
  const labelled = new Compartment();
  // Inside a shadow root CodeMirror's styles are constructed stylesheets (adoptedStyleSheets);
  // in the document itself they would be a <style> element, which the page's Content Security
  // Policy (style-src 'self') refuses.
  const root = options.parent.shadowRoot ?? options.parent.attachShadow({ mode: 'open' });
  root.replaceChildren();
  const view = new EditorView({
    root,
    parent: root,
    state: EditorState.create({
      doc: options.text,
      extensions: [
        lineNumbers(),
        highlightActiveLineGutter(),
        history(),
        // A caret that does not blink for whoever asks the system for less motion.
        drawSelection({ cursorBlinkRate: matchMedia('(prefers-reduced-motion: reduce)').matches ? 0 : 1200 }),
        indentOnInput(),
        bracketMatching(),
        highlightActiveLine(),
        glsl,
        syntaxHighlighting(highlight),
        lintGutter(),
        keymap.of([{ key: 'Mod-Enter', run: () => (options.onCompileNow(), true) }, indentWithTab, ...defaultKeymap, ...historyKeymap]),
        labelled.of(contentAttributes(options.label)),
        EditorView.updateListener.of((update) => {
          if (update.docChanged) options.onChange(update.state.doc.toString());
        }),
        theme,
      ],
    }),
  });

  return {
    view,
    text: () => view.state.doc.toString(),
    replace(text, nextFile) {
      file = nextFile;
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
    },
    showDiagnostics(diagnostics) {
      const doc = view.state.doc;
      const items: EditorDiagnostic[] = diagnostics.map((d) => {
        const inThisFile = d.at && d.at.file === file && d.at.line >= 1 && d.at.line <= doc.lines;
        const line = doc.line(inThisFile ? d.at!.line : 1);
        const where = d.at && !inThisFile ? `[${d.at.file}:${d.at.line}] ` : '';
        return { from: line.from, to: line.to, severity: d.severity, message: `${where}${d.message}` };
      });
      view.dispatch(setDiagnostics(view.state, items));
    },
    setLabel: (label) => view.dispatch({ effects: labelled.reconfigure(contentAttributes(label)) }),
    focus: () => view.focus(),
  };
}
