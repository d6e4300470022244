/** Offline use: what a part of the lesson not yet on this device says, and the control that fetches the whole lesson. */
import type { Section } from '../i18n';

export const offline: Section = {
  'offline.notYet': {
    es: 'Aún no está disponible sin conexión: esta parte de la lección ({name}) no se ha abierto nunca en este dispositivo, así que necesita la red una vez. Conéctate y ábrela, y desde entonces funcionará sin conexión; o, con conexión, pulsa «Hacer que toda la lección funcione sin conexión».',
    en: 'Not available offline yet: this part of the lesson ({name}) has never been opened on this device, so it needs the network once. Connect and open it, and from then on it works offline; or, while online, press “Make the whole lesson available offline”.',
  },
  'offline.stepNotYet': {
    es: '«{step}» necesita la red una vez: no se ha abierto nunca en este dispositivo y no hay conexión. Conéctate y ábrelo, y desde entonces funcionará sin conexión; o, con conexión, pulsa «Hacer que toda la lección funcione sin conexión», arriba.',
    en: '“{step}” needs the network once: it has never been opened on this device, and the network is gone. Connect and open it, and from then on it works offline; or, while online, press “Make the whole lesson available offline” at the top.',
  },
  'offline.region': { es: 'Sin conexión', en: 'Offline' },
  'offline.all': {
    es: 'Hacer que toda la lección funcione sin conexión ({size} por descargar)',
    en: 'Make the whole lesson available offline ({size} to download)',
  },
  'offline.progress': { es: 'Descarga de la lección para usarla sin conexión', en: 'Downloading the lesson for offline use' },
  'offline.working': { es: 'Descargando: {done} de {total}…', en: 'Downloading: {done} of {total}…' },
  'offline.cancel': { es: 'Cancelar', en: 'Cancel' },
  'offline.done': {
    es: 'Toda la lección está en este dispositivo ({size}): funciona sin conexión.',
    en: 'The whole lesson is on this device ({size}): it works offline.',
  },
  'offline.stopped': { es: 'Descarga cancelada: faltan {size}.', en: 'Download cancelled: {size} still to download.' },
  'offline.failed': {
    es: 'La descarga se ha detenido ({reason}): faltan {size}. Vuelve a intentarlo con conexión.',
    en: 'The download stopped ({reason}): {size} still to download. Try again while online.',
  },
};
