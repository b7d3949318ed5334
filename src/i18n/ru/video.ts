import type { video as en } from '../en/video';
import type { CatalogueOf } from '../types';

export const video = {
  'video.legend': 'Видео',
  'video.source': 'Что движется в видео',
  'video.sourceAnimation': 'Анимация, {seconds} с',
  'video.sourceNoAnimation': 'Анимация (в этой сцене её нет)',
  'video.sourceTurntable': 'Облёт: камера обходит точку, на которую смотрит',
  'video.turnLabel': 'Один оборот за',
  'video.turnSeconds': 'Секунд на один оборот камеры',
  'video.seconds': 'с',
  'video.sizeLabel': 'Размер',
  'video.width': 'Ширина видео в пикселях',
  'video.height': 'Высота видео в пикселях',
  'video.fps': 'Частота кадров',
  'video.fpsOption': '{fps} кадров в секунду',
  'video.format': 'Формат видео',
  'video.formatWebm': 'WebM (VP9 или VP8)',
  'video.formatMp4': 'MP4 (H.264)',
  'video.export': 'Экспорт видео',
  'video.cancel': 'Отмена',
  'video.progress': 'Ход экспорта видео',
  'video.loading': 'Загружается кодировщик видео…',
  'video.frame': 'Кадр {done} из {frames}',
  'video.badSize': 'Ширина и высота — чётные числа от {min} до {max}.',
  'video.badTurn': 'Один оборот — от {min} до {max} секунд.',
  'video.noAnimation': 'В этой сцене нет анимации: выберите облёт.',
  'video.codec.vp9': 'VP9 в WebM',
  'video.codec.vp8': 'VP8 в WebM',
  'video.codec.avc': 'H.264 в MP4',
  'video.report': {
    one: '{count} кадр, {width} × {height}, {fps} кадров/с, {codec}: {size}, готово за {seconds} с.',
    few: '{count} кадра, {width} × {height}, {fps} кадров/с, {codec}: {size}, готово за {seconds} с.',
    many: '{count} кадров, {width} × {height}, {fps} кадров/с, {codec}: {size}, готово за {seconds} с.',
    other: '{count} кадра, {width} × {height}, {fps} кадров/с, {codec}: {size}, готово за {seconds} с.',
  },
  'video.reportZip': {
    one: 'Этот браузер не умеет кодировать {format}, поэтому кадр сохранён как PNG в ZIP: {count} кадр, {width} × {height}, {size}, готово за {seconds} с.',
    few: 'Этот браузер не умеет кодировать {format}, поэтому кадры сохранены как PNG в ZIP: {count} кадра, {width} × {height}, {size}, готово за {seconds} с.',
    many: 'Этот браузер не умеет кодировать {format}, поэтому кадры сохранены как PNG в ZIP: {count} кадров, {width} × {height}, {size}, готово за {seconds} с.',
    other:
      'Этот браузер не умеет кодировать {format}, поэтому кадры сохранены как PNG в ZIP: {count} кадра, {width} × {height}, {size}, готово за {seconds} с.',
  },
  'video.zipTooLarge':
    'Кадры PNG заняли бы в ZIP больше 4 ГБ: выберите меньший размер, меньшую частоту кадров или более короткое видео.',
  'video.cancelled': 'Экспорт видео отменён.',
  'video.failed': 'Видео не создано: {reason}',
} as const satisfies CatalogueOf<typeof en>;
