import { defineStrings } from '../ui/i18n';

/** The app's own strings (page, widget frame, notices); widgets keep theirs in src/widgets/<id>/strings.ts. */
export const APP_STRINGS = defineStrings({
  en: {
    copyLink: 'Copy link',
    copyEmbedLink: 'Copy embed link',
    copyLabel: 'Copy a link to this {title} configuration',
    linkLabel: 'Link to this configuration',
    copied: 'Copied to the clipboard',
    selectToCopy: 'Select and copy this link',
    couldNotStart: 'This widget could not start: {message}',
    notUnderstood: 'Some link parameters were not understood:',
    dismiss: 'Dismiss this notice',
    noSuchWidget: 'There is no widget called “{id}”. Available: ',
    contents: 'Chapters',
    embed: 'Embed',
    embedLabel: 'Copy an iframe snippet that shows this {title} configuration in a slide',
    fullscreen: 'Fullscreen',
    fullscreenLabel: 'Show {title} full screen',
  },
  pl: {
    copyLink: 'Kopiuj link',
    copyEmbedLink: 'Kopiuj link do osadzenia',
    copyLabel: 'Kopiuj link do tej konfiguracji: {title}',
    linkLabel: 'Link do tej konfiguracji',
    copied: 'Skopiowano do schowka',
    selectToCopy: 'Zaznacz i skopiuj ten link',
    couldNotStart: 'Nie udało się uruchomić tego widżetu: {message}',
    notUnderstood: 'Niektóre parametry linku są niezrozumiałe:',
    dismiss: 'Zamknij to powiadomienie',
    noSuchWidget: 'Nie ma widżetu o nazwie „{id}”. Dostępne: ',
    contents: 'Rozdziały',
    embed: 'Osadź',
    embedLabel: 'Kopiuj kod iframe, który pokaże tę konfigurację ({title}) na slajdzie',
    fullscreen: 'Pełny ekran',
    fullscreenLabel: 'Pokaż {title} na pełnym ekranie',
  },
});
