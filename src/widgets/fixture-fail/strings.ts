import { defineStrings } from '../../ui/i18n';

/** Test fixture: only the strings the registry needs. */
export const STRINGS = defineStrings({
  en: { title: 'Test fixture: fixture-fail', summary: 'Test-only widget that fails on purpose.', intro: 'A widget that throws, for the error-boundary test.', description: 'A test fixture that throws an exception on request.' },
  pl: { title: 'Wzorzec testowy: fixture-fail', summary: 'Widżet testowy, który celowo zawodzi.', intro: 'Widżet, który rzuca wyjątek, do testu granicy błędów.', description: 'Wzorzec testowy, który na żądanie rzuca wyjątek.' },
});
