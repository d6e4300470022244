/**
 * The classic mistakes of each step, as shader variants: the step's solution with a few exact
 * edits. The check renders each one like the student's shader, and when the student's matches
 * a mistake better than the solution, it names that mistake (its texts are in the table of
 * texts: `exercise.mistake.<id>.name` and `.why`, in Spanish and English).
 *
 * Every `find` is code, never a comment, and occurs exactly once in its step's solution in every
 * language (a unit test holds the catalogue to the shaders, so an edit of a step's shader cannot
 * quietly make a mistake equal the solution, and a mistake is the same code whatever the language).
 *
 * Two mistakes the lesson's students make are not here on purpose:
 * - T and N left in object space: in this lab the vertex shader (which the student does not edit)
 *   already carries them to world space; the fragment shader's own slip of that family is
 *   `n * TBN`, which applies the inverse, and is here.
 * - A texture bound to the wrong unit by the program: the units are set by the lab, once; what a
 *   shader can get wrong is which sampler it reads or a sampler name the lab never sets (then it
 *   reads unit 0): both are here.
 */
export interface Mistake {
  /** Its texts' key: `exercise.mistake.<id>.*`. One id may serve several steps. */
  id: string;
  edits: ReadonlyArray<readonly [find: string, replace: string]>;
}

const MISTAKES: Readonly<Record<string, readonly Mistake[]>> = {
  colour: [
    {
      id: 'tex-image',
      edits: [
        ['uniform sampler2D tex_diffuse;', 'uniform sampler2D tex_image;'],
        ['#define COLOUR_TEXTURE tex_diffuse', '#define COLOUR_TEXTURE tex_image'],
      ],
    },
    { id: 'texel-without-srgb', edits: [['fragColor = vec4(linearToSrgb(albedo), 1.0);', 'fragColor = vec4(albedo, 1.0);']] },
    { id: 'v-flipped', edits: [['texture(COLOUR_TEXTURE, v_uv)', 'texture(COLOUR_TEXTURE, vec2(v_uv.x, 1.0 - v_uv.y))']] },
  ],
  diffuse: [
    { id: 'linear-without-srgb', edits: [['fragColor = vec4(linearToSrgb(colour), 1.0);', 'fragColor = vec4(colour, 1.0);']] },
    { id: 'gamma-22', edits: [['fragColor = vec4(linearToSrgb(colour), 1.0);', 'fragColor = vec4(pow(colour, vec3(1.0 / 2.2)), 1.0);']] },
    { id: 'no-max', edits: [['max(dot(N, u_lightDirection), 0.0)', 'dot(N, u_lightDirection)']] },
    { id: 'light-reversed', edits: [['max(dot(N, u_lightDirection), 0.0)', 'max(dot(N, -u_lightDirection), 0.0)']] },
    { id: 'no-ambient', edits: [['albedo * (u_ambient + (1.0 - u_ambient) * diffuse)', 'albedo * diffuse']] },
    { id: 'vertex-normal-not-normalised', edits: [['vec3 N = normalize(v_normal);', 'vec3 N = v_normal;']] },
  ],
  'no-tbn': [
    { id: 'map-not-read', edits: [['normalize(texture(tex_normals, v_uv).rgb * 2.0 - 1.0)', 'normalize(v_normal)']] },
    { id: 'no-unpack', edits: [['texture(tex_normals, v_uv).rgb * 2.0 - 1.0', 'texture(tex_normals, v_uv).rgb']] },
    { id: 'colour-as-normals', edits: [['texture(tex_normals, v_uv)', 'texture(tex_diffuse, v_uv)']] },
    {
      id: 'sampler-misspelt',
      edits: [
        ['uniform sampler2D tex_normals;', 'uniform sampler2D tex_normal;'],
        ['texture(tex_normals, v_uv)', 'texture(tex_normal, v_uv)'],
      ],
    },
  ],
  tbn: [
    { id: 'cross-t-n', edits: [['vec3 B = cross(N, T);', 'vec3 B = cross(T, N);']] },
    { id: 'map-normal-as-world', edits: [['N = TBN * n;', 'N = n;']] },
    { id: 'tbn-transposed', edits: [['N = TBN * n;', 'N = n * TBN;']] },
    { id: 'tangent-not-normalised', edits: [['vec3 T = normalize(v_tangent);', 'vec3 T = v_tangent;']] },
    { id: 'no-unpack', edits: [['texture(tex_normals, v_uv).rgb * 2.0 - 1.0', 'texture(tex_normals, v_uv).rgb']] },
  ],
  normalize: [
    { id: 'no-normalise', edits: [['n = normalize(n);', '']] },
    { id: 'no-unpack', edits: [['texture(tex_normals, v_uv).rgb * 2.0 - 1.0', 'texture(tex_normals, v_uv).rgb']] },
    {
      id: 'normalise-before-unpack',
      edits: [
        ['texture(tex_normals, v_uv).rgb * 2.0 - 1.0', 'texture(tex_normals, v_uv).rgb'],
        ['n = normalize(n);', 'n = normalize(n) * 2.0 - 1.0;'],
      ],
    },
    { id: 'cross-t-n', edits: [['vec3 B = cross(N, T);', 'vec3 B = cross(T, N);']] },
    { id: 'tbn-transposed', edits: [['N = TBN * n;', 'N = n * TBN;']] },
  ],
  'z-stripped': [
    {
      id: 'sqrt-no-clamp',
      edits: [['vec3 n = vec3(xy, sqrt(max(0.0, 1.0 - dot(xy, xy))));', 'vec3 n = vec3(xy, sqrt(1.0 - dot(xy, xy)));']],
    },
    {
      id: 'no-sqrt',
      edits: [['vec3 n = vec3(xy, sqrt(max(0.0, 1.0 - dot(xy, xy))));', 'vec3 n = vec3(xy, max(0.0, 1.0 - dot(xy, xy)));']],
    },
    { id: 'z-from-blue', edits: [['vec3 n = vec3(xy, sqrt(max(0.0, 1.0 - dot(xy, xy))));', 'vec3 n = texel.rgb * 2.0 - 1.0;']] },
    { id: 'xy-not-unpacked', edits: [['vec2 xy = texel.rg * 2.0 - 1.0;', 'vec2 xy = texel.rg;']] },
  ],
};

/** The known mistakes of a step (none for a step without an exercise). Pure data: no shader imports, so Node reads it too. */
export function mistakesOf(stepId: string): readonly Mistake[] {
  return MISTAKES[stepId] ?? [];
}

export class MistakeEditError extends Error {
  override readonly name = 'MistakeEditError';
}

/** The solution with the mistake's edits; throws when a `find` is not exactly once in it. */
export function mistakeText(solution: string, mistake: Mistake): string {
  let text = solution;
  for (const [find, replace] of mistake.edits) {
    const first = text.indexOf(find);
    if (first < 0 || text.indexOf(find, first + 1) >= 0) {
      throw new MistakeEditError(`The mistake "${mistake.id}" expects "${find}" exactly once in the solution.`);
    }
    text = text.slice(0, first) + replace + text.slice(first + find.length);
  }
  return text;
}

/** Every step id that has mistakes. */
export function stepsWithMistakes(): string[] {
  return Object.keys(MISTAKES);
}
