// The lesson's fragment shader: diffuse light times the colour texel, normal-mapped.
// Effects arrive as #defines from the scene: DIFFUSE, SPECULAR, LIGHTING_ONLY, NORMAL_MAP,
// Z_FROM_XY, NORMAL_XY_AG, NORMAL_XY_RA, ERROR_VIEW, COURSE_SAMPLER_NAME, NORMAL_MATRIX (read
// by the vertex shader), and from the measurements FLOAT_TARGET, GBUFFER, SAMPLE_LEVEL0 and the
// accuracy variants NO_NORMALIZE, NO_REORTHOGONALIZE, DERIVATIVE_TBN, MEDIUMP. Only what a
// scene declares is compiled in.
#ifdef MEDIUMP
precision mediump float; // half the bits on many phones; SwiftShader computes in 32 bits anyway
#else
precision highp float;
#endif

in vec2 v_uv;
in vec3 v_normal;
in vec3 v_tangent;
in float v_bitangentSign;
in vec3 v_worldPosition;

out vec4 fragColor;

#if defined(GBUFFER)
// For the accuracy measurement: where each pixel is (uv) and which face (its normal in object
// space, before the model matrix), so the CPU can compute the exact normal there in double precision.
in vec3 v_objectNormal;

void main() {
  fragColor = vec4(v_uv, v_objectNormal.x * 4.0 + v_objectNormal.y * 2.0 + v_objectNormal.z, 1.0);
}

#elif defined(ERROR_VIEW)
// unit 2: the angle between each decoded texel's normal and the source's, as a colour ramp.
// Its texels are already display colours: no lighting, no sRGB encoding.
uniform sampler2D tex_error;

void main() {
  fragColor = vec4(texture(tex_error, v_uv).rgb, 1.0);
}

#else

#ifdef COURSE_SAMPLER_NAME
// The course text's slip: it declares tex_image but the program looks up "tex_diffuse".
// That lookup finds nothing, so uniform1i(…, 0) does nothing, and the picture is right only
// because an unset sampler reads unit 0, where the colour texture happens to be bound.
uniform sampler2D tex_image;
#define COLOUR_TEXTURE tex_image
#else
uniform sampler2D tex_diffuse; // unit 0: the colour texture, sRGB, decoded to linear by the sampler
#define COLOUR_TEXTURE tex_diffuse
#endif

#ifdef NORMAL_MAP
uniform sampler2D tex_normals; // unit 1: the normal map, linear data
// True for a map whose rows run top first on the GPU (an ASTC or BC7 file someone brought, whose
// blocks cannot be turned over without decoding them): it is read at (u, 1 − v), as glTF and
// three.js read compressed textures. The lesson's own maps are in GL's order and leave it false.
uniform bool u_normalRowsTopDown;
#endif

#ifdef DIFFUSE
uniform vec3 u_lightDirection; // world space, unit length, pointing towards the light
uniform float u_ambient;       // so that the faces turned away stay readable
#endif

#ifdef SPECULAR
uniform vec3 u_cameraPosition; // world space
uniform float u_shininess;     // the Blinn–Phong exponent
#endif

#include <srgb>
#include <normal_unpack>
#include <safe_math>

void main() {
#ifdef LIGHTING_ONLY
  vec3 albedo = vec3(0.5); // a neutral grey: only the light varies, so only the normals show
#else
  vec3 albedo = texture(COLOUR_TEXTURE, v_uv).rgb;
#endif
  // Interpolation shortens the vertex normal between vertices: renormalise (guarded: a
  // degenerate triangle can interpolate to nothing).
  vec3 N = safeNormalize(v_normal, vec3(0.0, 0.0, 1.0));

#ifdef NORMAL_MAP
#ifdef DERIVATIVE_TBN
  // No tangent attribute at all: T and B from how position and uv change across the screen
  // (Schüler, "Normal Mapping without Precomputed Tangents", ShaderX5 / 2013).
  vec3 dp1 = dFdx(v_worldPosition), dp2 = dFdy(v_worldPosition);
  vec2 duv1 = dFdx(v_uv), duv2 = dFdy(v_uv);
  vec3 dp2perp = cross(dp2, N), dp1perp = cross(N, dp1);
  vec3 T = dp2perp * duv1.x + dp1perp * duv2.x;
  vec3 Bd = dp2perp * duv1.y + dp1perp * duv2.y;
  // Scale-invariant frame; the guard stops a zero derivative (a pixel-sized face) becoming NaN.
  float frameScale = inversesqrt(max(max(dot(T, T), dot(Bd, Bd)), 1e-30));
  T *= frameScale;
#else
  vec3 T = v_tangent;
#endif
#if !defined(NO_REORTHOGONALIZE) && !defined(DERIVATIVE_TBN)
  // Each vertex's T is perpendicular to its N, but their blend across a triangle need not be
  // (on a sphere it is not), nor are they under mat3(model) with a non-uniform scale: Gram–Schmidt,
  // per fragment. (The normal matrix keeps them perpendicular by itself: (M t)·(M⁻ᵀ n) = t·n = 0.)
  T -= N * dot(N, T);
#endif
  // A tangent with no direction left (parallel to N, or from a degenerate face): any perpendicular.
  T = safeNormalize(T, safeNormalize(cross(N, abs(N.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)), vec3(1.0, 0.0, 0.0)));
#ifdef DERIVATIVE_TBN
  vec3 B = safeNormalize(Bd * frameScale, cross(N, T)); // the handedness comes with the derivatives
#else
  // The lesson's B = cross(N, T), times the handedness: −1 where the UVs are mirrored.
  vec3 B = v_bitangentSign * cross(N, T);
#endif
  mat3 TBN = mat3(T, B, N);      // columns: tangent space → world space
  vec2 normalUV = u_normalRowsTopDown ? vec2(v_uv.x, 1.0 - v_uv.y) : v_uv;
#ifdef SAMPLE_LEVEL0
  vec4 texel = textureLod(tex_normals, normalUV, 0.0); // the accuracy measurement: level 0, as its CPU reference
#else
  vec4 texel = texture(tex_normals, normalUV);
#endif
#if defined(NORMAL_XY_AG)
  vec3 n = normalFromXY(texel.ag);            // DXT5nm: x in alpha, y in green; z rebuilt
#elif defined(NORMAL_XY_RA)
  // ASTC as ARM's astcenc -normal stores it: x in red (and green and blue), y in alpha; z rebuilt.
  vec3 n = normalFromXY(texel.ra);
#elif defined(Z_FROM_XY)
  vec3 n = normalFromXY(texel.rg);            // z rebuilt from x² + y² + z² = 1
#else
  // Unpack [0,1] → [−1,1] and normalise: 8-bit and BC1 texels are not unit (a mid-grey texel
  // would be the zero vector, hence the guard).
#ifdef NO_NORMALIZE
  vec3 n = texel.rgb * 2.0 - 1.0;                                        // the accuracy variant: as it comes
#else
  vec3 n = safeNormalize(texel.rgb * 2.0 - 1.0, vec3(0.0, 0.0, 1.0));
#endif
#endif
#ifdef NO_NORMALIZE
  N = TBN * n; // no renormalising anywhere: the variant's whole point
#else
  N = safeNormalize(TBN * n, N);
#endif
#endif

#ifdef DIFFUSE
  float diffuse = max(dot(N, u_lightDirection), 0.0);
  vec3 colour = albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
#ifdef SPECULAR
  // Blinn–Phong: the half vector between the light and the eye. A highlight turns with the
  // normal much faster than N·L does (its exponent), so a normal map's errors show in it.
  // (n + 8) / 8 keeps a sharper highlight about as bright in total (Akenine-Möller et al.,
  // Real-Time Rendering, 4th ed., §9.8); none where the light is behind the surface.
  vec3 V = safeNormalize(u_cameraPosition - v_worldPosition, N);
  vec3 H = safeNormalize(u_lightDirection + V, N);
  float highlight = diffuse > 0.0 ? pow(max(dot(N, H), 0.0), u_shininess) * (u_shininess + 8.0) / 8.0 : 0.0;
  colour += vec3(0.35 * highlight);
#endif
#else
  float diffuse = 1.0;
  vec3 colour = albedo;
#endif
#ifdef FLOAT_TARGET
  // The stability check: the shaded normal and the light, unclamped, into a float target.
  fragColor = vec4(N, diffuse);
#else
  fragColor = vec4(linearToSrgb(colour), 1.0);
#endif
}

#endif
