// What a catalogue is made of. A message is text with {named} placeholders, or, where a
// number decides the wording, one text per plural category of the language
// (Intl.PluralRules: English has one/other, Russian one/few/many/other), chosen by {count}.

export interface PluralMessage {
  one: string;
  few?: string;
  many?: string;
  other: string;
}

export type Message = string | PluralMessage;

/** A catalogue with exactly the keys of `Source`: a missing or an extra key is a type error. */
export type CatalogueOf<Source> = { readonly [K in keyof Source]: Message };

type PlaceholdersIn<S> = S extends `${string}{${infer Name}}${infer Rest}` ? Name | PlaceholdersIn<Rest> : never;

/** The placeholder names a message takes; a plural message also takes `count`. */
export type PlaceholdersOf<M> = M extends string
  ? PlaceholdersIn<M>
  : M extends PluralMessage
    ? PlaceholdersIn<M[keyof M]> | 'count'
    : never;
