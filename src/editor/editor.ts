/**
 * The fragment-shader editor: CodeMirror 6 with the lab's GLSL mode, line numbers, bracket
 * matching, undo/redo, and the compiler's diagnostics on their lines. Loaded after the first
 * frame (a dynamic import), so the lesson's cube never waits for it.
 */
import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import { bracketMatching, defaultHighlightStyle, indentOnInput, syntaxHighlighting } from '@codemirror/language';
import { lintGutter, setDiagnostics, type Diagnostic as EditorDiagnostic } from '@codemirror/lint';
import { EditorState } from '@codemirror/state';
import { EditorView, drawSelection, highlightActiveLine, highlightActiveLineGutter, keymap, lineNumbers } from '@codemirror/view';
import type { Diagnostic } from '../shader/info-log';
import { glsl } from './glsl';

export interface ShaderEditorOptions {
  parent: HTMLElement;
  text: string;
  /** The file the editor holds, to place diagnostics: others (chunks) go on line 1. */
  file: string;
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
  focus(): void;
}

const theme = EditorView.theme(
  {
    '&': { backgroundColor: '#15181d', color: '#e8e6e3', fontSize: '13px', height: '100%' },
    '.cm-content': { fontFamily: "ui-monospace, 'SFMono-Regular', Menlo, monospace", caretColor: '#e8e6e3' },
    '.cm-gutters': { backgroundColor: '#15181d', color: '#7d828c', border: 'none' },
    '.cm-activeLine': { backgroundColor: '#1d2128' },
    '.cm-activeLineGutter': { backgroundColor: '#1d2128' },
    '&.cm-focused': { outline: '3px solid #7fb2ff' },
    '.cm-scroller': { overflow: 'auto' },
  },
  { dark: true },
);

export function createShaderEditor(options: ShaderEditorOptions): ShaderEditor {
  let file = options.file;
  const view = new EditorView({
    parent: options.parent,
    state: EditorState.create({
      doc: options.text,
      extensions: [
        lineNumbers(),
        highlightActiveLineGutter(),
        history(),
        drawSelection(),
        indentOnInput(),
        bracketMatching(),
        highlightActiveLine(),
        glsl,
        syntaxHighlighting(defaultHighlightStyle),
        lintGutter(),
        keymap.of([
          { key: 'Mod-Enter', run: () => (options.onCompileNow(), true) },
          indentWithTab,
          ...defaultKeymap,
          ...historyKeymap,
        ]),
        EditorView.contentAttributes.of({ 'aria-label': options.label }),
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
    focus: () => view.focus(),
  };
}
