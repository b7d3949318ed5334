// The gallery: its groups, the presets' titles (as their documents hold them) and the
// lessons' sentences, one for each way the marching loop fails.
export const lessons = {
  'gallery.figures': 'The paper’s figures',
  'gallery.operators': 'Operators',
  'gallery.lessons': 'Lessons: when marching fails',
  'gallery.derive': 'Lessons: write the distance yourself',
  'gallery.more': 'More',
  'gallery.motion': 'In motion',
  'preset.anim-pulse': 'In motion — a pulsing smooth union',
  'preset.anim-menger-flight': 'In motion — a flight into the Menger sponge (Fig. 6)',
  'preset.anim-mandelbulb-power': 'In motion — the Mandelbulb’s power from 2 to 8 (Fig. 8)',
  'preset.fig3-flat': 'Fig. 3 — primitives, flat colour (no lighting)',
  'preset.fig4-phong': 'Fig. 4 — the same primitives with Phong lighting',
  'preset.fig5-menger-outside': 'Fig. 5 — the Menger sponge from outside',
  'preset.fig6-menger-inside': 'Fig. 6 — inside the Menger sponge',
  'preset.fig7-terrain': 'Fig. 7 — mountains from Perlin noise',
  'preset.fig8-mandelbulb': 'Fig. 8 — the Mandelbulb',
  'preset.lesson1-few-iterations': 'Lesson 1 — too few iterations',
  'preset.lesson2-big-threshold': 'Lesson 2 — threshold too large',
  'preset.lesson3-short-zfar': 'Lesson 3 — ZFAR too short',
  'preset.lesson4-bound-overstep': 'Lesson 4 — a non-exact SDF stepped too far',
  'preset.lesson5-over-relaxation': 'Lesson 5 — over-relaxation too strong',
  'preset.lesson6-derive-the-sphere': 'Lesson 6 — derive the sphere: sdf(P) = length(P − C) − r',
  'preset.ops-blends': 'Blends from hg_sdf — chamfer union and intersection, stairs, round',
  'preset.ops-boolean': 'Booleans — union, intersection, subtraction, xor',
  'preset.ops-deform': 'Deformations — twist, bend, displace',
  'preset.ops-formula': 'Formulas — a distance you write, and a warp',
  'preset.ops-modifiers': 'Modifiers — round, onion, elongate',
  'preset.ops-repeat': 'Repetition — infinite, limited and polar',
  'preset.ops-smooth': 'Smooth booleans — the seams melt',
  'preset.ops-symmetry': 'Symmetry — mirror and several axes',
  'preset.ops-transforms': 'Transforms — translate, rotate, scale',
  'lesson.lesson1-few-iterations':
    'Too few iterations: rays that pass close to a silhouette take many tiny steps and run out before they get past it, so they are drawn as hits on the nearest object — a halo of false surface around every edge.',
  'lesson.lesson2-big-threshold':
    'Threshold too large: a ray stops as soon as it is within the threshold of a surface, so every shape swells by that much and thin gaps close into blobs.',
  'lesson.lesson3-short-zfar':
    'ZFAR too short: rays give up at ZFAR, so everything farther away is cut off and shows the background.',
  'lesson.lesson4-bound-overstep':
    'A non-exact SDF stepped too far: a twisted box’s distance overestimates, so full steps jump into the surface and leave holes; a relaxation below 1 takes safe steps.',
  'lesson.lesson5-over-relaxation':
    'Over-relaxation too strong: steps of almost twice the distance overshoot, and where the distance is only approximate (this rippled sphere) the safeguard cannot tell, so the surface gets holes that plain steps do not make.',
  'lesson.lesson6-derive-the-sphere':
    'The paper’s section 2: the nearest point of a sphere lies on the line from its centre C, so sdf(P) = |P − C| − r. Here it is typed as a formula, length(p - vec3(a, b, c)) - d, with C = (a, b, c) and r = d on sliders; add the catalogue’s sphere with the same centre and radius and it covers this one pixel for pixel.',
} as const;
