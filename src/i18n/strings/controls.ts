/** The controls beside the cube and the loupe under it (index.html, src/app/controls.ts, src/ui/loupe.ts). */
import type { Section } from '../i18n';

export const controls: Section = {
  'controls.panel': { es: 'Controles', en: 'Controls' },
  'controls.effects': { es: 'Efectos', en: 'Effects' },
  'controls.fx.diffuse': { es: 'Luz difusa, max(N·L, 0)', en: 'Diffuse light, max(N·L, 0)' },
  'controls.fx.specular': {
    es: 'Brillo especular (Blinn–Phong): donde se notan los errores del mapa de normales',
    en: 'Specular highlight (Blinn–Phong): where normal-map errors show',
  },
  'controls.shininess': { es: 'Exponente especular:', en: 'Shininess:' },
  'controls.fx.lightingOnly': {
    es: 'Solo iluminación (gris en lugar de la textura de color)',
    en: 'Lighting only (grey instead of the colour texture)',
  },
  'controls.fx.normalMap': { es: 'Mapa de normales a través de TBN', en: 'Normal map through TBN' },
  'controls.fx.errorView': { es: 'Ver el error angular de cada mapa', en: 'Show the angular error of each map' },
  /** Followed by the sampler's name, `tex_image`, in parentheses. */
  'controls.fx.courseSamplerName': {
    es: 'Declarar el sampler como lo hace el enunciado',
    en: 'Declare the sampler as the course text does',
  },
  /** Followed by `mat3(model)` and a closing parenthesis. */
  'controls.fx.normalMatrix': {
    es: 'Normales con la inversa traspuesta (sin marcar, como en el enunciado:',
    en: 'Normals through the inverse transpose (off: the lesson’s',
  },
  'controls.meshes': { es: 'Malla y bases tangentes', en: 'Mesh and tangent frames' },
  'controls.mesh': { es: 'Malla', en: 'Mesh' },
  'controls.mesh.cube': { es: 'El cubo de la práctica', en: 'The lesson’s cube' },
  'controls.mesh.scaled-cube': { es: 'El cubo, con escala no uniforme', en: 'The cube, scaled non-uniformly' },
  'controls.mesh.sphere': { es: 'Esfera', en: 'Sphere' },
  'controls.mesh.torus-knot': { es: 'Nudo toroidal', en: 'Torus knot' },
  'controls.mesh.hard-cases': { es: 'Casos difíciles', en: 'Hard cases' },
  'controls.overlay': {
    es: 'Dibujar las bases tangentes: T en rojo, B en verde (más oscuro donde las UV están en espejo), N en azul',
    en: 'Draw the tangent frames: T red, B green (dark where mirrored), N blue',
  },
  'controls.overlayAt': { es: 'Dónde', en: 'At' },
  'controls.overlayAt.vertices': { es: 'en cada vértice', en: 'each vertex' },
  'controls.overlayAt.faces': { es: 'en el centro de cada triángulo', en: 'each triangle’s centre' },
  'controls.overlayLength': { es: 'Longitud', en: 'Length' },
  'controls.overlayOnTop': { es: 'Dibujar por encima (sin marcar: con prueba de profundidad)', en: 'Draw on top (off: depth-tested)' },
  'controls.maps': { es: 'Mapas de normales', en: 'Normal maps' },
  'controls.map': { es: 'Mapa', en: 'Map' },
  'controls.left': { es: 'Izquierda', en: 'Left' },
  'controls.right': { es: 'Derecha', en: 'Right' },
  'controls.device': { es: 'Dispositivo', en: 'Device' },
  'controls.device.browser': { es: 'este navegador', en: 'this browser' },
  'controls.device.desktop': { es: 'Escritorio (S3TC, RGTC, BPTC)', en: 'Desktop (S3TC, RGTC, BPTC)' },
  'controls.device.android': { es: 'Android (ETC2/EAC, ASTC)', en: 'Android (ETC2/EAC, ASTC)' },
  'controls.device.iphone': { es: 'iPhone (ASTC, ETC2)', en: 'iPhone (ASTC, ETC2)' },
  'controls.device.core': { es: 'WebGL2 sin extensiones', en: 'WebGL2 core, no extensions' },
  'controls.right.none': { es: 'ninguno (sin dividir)', en: 'none (no split)' },
  'controls.light': { es: 'Luz', en: 'Light' },
  'controls.azimuth': { es: 'Alrededor:', en: 'Around:' },
  'controls.elevation': { es: 'Altura:', en: 'Height:' },
  'controls.camera': { es: 'Cámara', en: 'Camera' },
  'controls.resetView': { es: 'Restablecer la vista', en: 'Reset view' },
  'controls.status': { es: 'Estado', en: 'Status' },
  'controls.status.title': { es: 'Lo que ha recibido la GPU', en: 'What the GPU got' },
  'loupe.on': { es: 'Lupa', en: 'Loupe' },
  'loupe.zoom': { es: 'Aumento', en: 'Zoom' },
  'loupe.grid': { es: 'Rejilla de píxeles', en: 'Pixel grid' },
  'loupe.left': {
    es: 'El punto bajo la lupa, dibujado con el mapa de la izquierda',
    en: 'The spot under the loupe, drawn with the left map',
  },
  'loupe.right': { es: 'El mismo punto, dibujado con el mapa de la derecha', en: 'The same spot, drawn with the right map' },
  'loupe.pinned': {
    es: 'Fijada: haz clic en el cubo (o tócalo) para que vuelva a seguir al puntero; Alt + flechas la mueven.',
    en: 'Pinned: click the cube (or tap) to let it follow again; Alt + arrows move it.',
  },
  'loupe.following': {
    es: 'Sigue al puntero: haz clic en el cubo (o tócalo) para fijarla.',
    en: 'Following the pointer: click the cube (or tap) to pin it.',
  },
};
