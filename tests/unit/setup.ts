// Every fast-check property runs from the tests' fixed seed, so a failure seen once is seen again.
import fc from 'fast-check';
import { PROPERTY_SEED } from '../shared/random';

fc.configureGlobal({ seed: PROPERTY_SEED });
