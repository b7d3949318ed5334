import type { embed as en } from '../en/embed';
import type { CatalogueOf } from '../types';

export const embed = {
  'embed.open': 'Открыть в marchlab',
  'embed.openTitle': 'Открыть эту сцену в полном редакторе, в новой вкладке',
  'embed.play': 'Пуск',
  'embed.pause': 'Пауза',
  'embed.playLabel': 'Запустить или остановить анимацию',
  'embed.sliders': 'Параметры сцены',
  'embed.sliderOfNode': '{node}: {param}',
  'embed.defaultTitle': 'Сцена marchlab',
  'embed.dialog': 'Поделиться сценой',
  'embed.close': 'Закрыть',
  'embed.link': 'Ссылка',
  'embed.snippet': 'Встроить в страницу',
  'embed.transparent': 'Прозрачный фон',
  'embed.copyLink': 'Копировать ссылку',
  'embed.copySnippet': 'Копировать',
  'embed.snippetCopied': '<iframe> скопирован: вставьте его в HTML страницы.',
  'embed.snippetRefused': 'Браузер не дал скопировать: выделите текст и скопируйте его сами.',
} as const satisfies CatalogueOf<typeof en>;
