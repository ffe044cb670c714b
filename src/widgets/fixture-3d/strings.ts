import { defineStrings } from '../../ui/i18n';

/** Test fixture: only the strings the registry needs. */
export const STRINGS = defineStrings({
  en: { title: 'Test fixture: fixture-3d', summary: 'Test-only fixture for the shared parts.', intro: 'A test fixture.', description: 'A test fixture for the shared parts.' },
  pl: { title: 'Wzorzec testowy: fixture-3d', summary: 'Wzorzec testowy części wspólnych.', intro: 'Wzorzec testowy.', description: 'Wzorzec testowy części wspólnych.' },
});
