/**
 * The lesson panel's own texts (the steps' texts are src/lesson/steps.ts): its buttons, the
 * compile status line, its notes, and the editor's (src/editor/) labels and messages.
 */
import type { Section } from '../i18n';

export const lesson: Section = {
  'lesson.steps': { es: 'Pasos de la lección', en: 'Lesson steps' },
  'lesson.language': { es: 'Idioma', en: 'Language' },
  'lesson.compile': { es: 'Compilar (Ctrl+Intro)', en: 'Compile (Ctrl+Enter)' },
  'lesson.reset': { es: 'Restaurar el paso', en: 'Reset step' },
  'lesson.share': { es: 'Compartir', en: 'Share' },
  'lesson.download': { es: 'Descargar .glsl', en: 'Download .glsl' },
  'lesson.editor': {
    es: 'Shader de fragmentos, editable. Tab sangra la línea; Escape y luego Tab sale del editor',
    en: 'Fragment shader, editable. Tab indents; Escape then Tab leaves the editor',
  },
  'lesson.editor.loading': { es: 'Shader de fragmentos (el editor se está cargando)', en: 'Fragment shader (the editor is loading)' },
  'lesson.waiting': {
    es: 'esperando a la GPU: se compila cuando vuelva el contexto',
    en: 'waiting for the GPU: it compiles when the context is back',
  },
  'lesson.noWebGL': { es: 'sin WebGL2: aquí no se puede compilar nada', en: 'no WebGL2: nothing can be compiled here' },
  'lesson.compiled': { es: 'compilado en {ms} ms', en: 'compiled in {ms} ms' },
  /** The status line's count of the compiler's messages: "2 errors, 1 warning". */
  'lesson.errors.one': { es: '{count} error', en: '{count} error' },
  'lesson.errors.other': { es: '{count} errores', en: '{count} errors' },
  'lesson.warnings.one': { es: '{count} aviso', en: '{count} warning' },
  'lesson.warnings.other': { es: '{count} avisos', en: '{count} warnings' },
  'lesson.noMessages': { es: 'sin mensajes', en: 'no messages' },
  'lesson.linkCopied': { es: 'Enlace copiado: lleva este shader en la URL.', en: 'Link copied: it carries this shader in the URL.' },
  'lesson.linkReady': {
    es: 'El enlace de la barra de direcciones lleva ahora este shader.',
    en: 'The link in the address bar now carries this shader.',
  },
  /** Said when the language changes and the editor keeps the student's text (its comments stay as they were). */
  'lesson.keptText': {
    es: 'Se conserva tu texto tal como está: sus comentarios no cambian de idioma. «Restaurar el paso» trae el del paso en español.',
    en: 'Your text is kept as it is: its comments do not change language. “Reset step” brings the step’s own, in English.',
  },
  'lesson.sharedProblem': { es: '{problem} Se muestra el shader del propio paso.', en: '{problem} The step’s own shader is shown.' },
  'lesson.samplerClash': {
    es: 'Los samplers "{a}" y "{b}" leen los dos la unidad de textura {unit}: uno de ellos lee la textura del otro.',
    en: 'Samplers "{a}" and "{b}" both read texture unit {unit}: one of them reads the other\'s texture.',
  },
  'lesson.editorFailed': { es: 'El editor no se ha podido cargar: {reason}', en: 'The editor could not load: {reason}' },
  'editor.save.noStorage': {
    es: 'Este navegador no deja que la página guarde nada, así que tus cambios no se guardan. Descarga el shader para conservarlo.',
    en: 'This browser does not let the page store anything, so your edits are not saved. Download the shader to keep it.',
  },
  'editor.save.tooLong': {
    es: 'Este shader es demasiado largo para guardarlo aquí; descárgalo para conservarlo.',
    en: 'This shader is too long to save here; download it to keep it.',
  },
  'editor.save.full': {
    es: 'El almacenamiento del navegador está lleno o ha rechazado el guardado, así que tus últimos cambios no se guardan. Descarga el shader para conservarlo.',
    en: 'The browser’s storage is full or refused the save, so your latest edits are not saved. Download the shader to keep it.',
  },
  'editor.share.badCharacters': {
    es: 'El shader compartido en este enlace está dañado (caracteres inesperados).',
    en: 'The shared shader in this link is damaged (unexpected characters).',
  },
  'editor.share.damaged': { es: 'El shader compartido en este enlace está dañado.', en: 'The shared shader in this link is damaged.' },
  'editor.share.tooLongToShare': {
    es: 'Este shader es demasiado largo para compartirlo en un enlace ({length} caracteres; el límite es {limit}). Descárgalo en su lugar.',
    en: 'This shader is too long to share in a link ({length} characters; the limit is {limit}). Download it instead.',
  },
  'editor.share.hashTooLong': {
    es: 'El shader compartido en este enlace es demasiado largo para ser de verdad; se muestra el shader del propio paso.',
    en: 'The shared shader in this link is too long to be real; the step’s own shader is shown.',
  },
  'editor.share.notUnpacked': {
    es: 'El shader compartido en este enlace está dañado y no se ha podido descomprimir.',
    en: 'The shared shader in this link is damaged and could not be unpacked.',
  },
  'editor.share.textTooLong': {
    es: 'El shader compartido en este enlace es demasiado largo; se muestra el shader del propio paso.',
    en: 'The shared shader in this link is too long; the step’s own shader is shown.',
  },
  'editor.share.notText': { es: 'El shader compartido en este enlace no es texto.', en: 'The shared shader in this link is not text.' },
  'editor.share.unreadable': {
    es: 'El shader compartido en este enlace no se ha podido leer.',
    en: 'The shared shader in this link could not be read.',
  },
};
