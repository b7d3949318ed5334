// One sentence for each lesson preset: what goes wrong, and why (or, for a derivation, what to do).
export const LESSONS: Readonly<Record<string, string>> = {
  'lesson1-few-iterations':
    'Too few iterations: rays that pass close to a silhouette take many tiny steps and run out before they get past it, so they are drawn as hits on the nearest object — a halo of false surface around every edge.',
  'lesson2-big-threshold':
    'Threshold too large: a ray stops as soon as it is within the threshold of a surface, so every shape swells by that much and thin gaps close into blobs.',
  'lesson3-short-zfar':
    'ZFAR too short: rays give up at ZFAR, so everything farther away is cut off and shows the background.',
  'lesson4-bound-overstep':
    'A non-exact SDF stepped too far: a twisted box’s distance overestimates, so full steps jump into the surface and leave holes; a relaxation below 1 takes safe steps.',
  'lesson5-over-relaxation':
    'Over-relaxation too strong: steps of almost twice the distance overshoot, and where the distance is only approximate (this rippled sphere) the safeguard cannot tell, so the surface gets holes that plain steps do not make.',
  'lesson6-derive-the-sphere':
    'The paper’s section 2: the nearest point of a sphere lies on the line from its centre C, so sdf(P) = |P − C| − r. Here it is typed as a formula, length(p - vec3(a, b, c)) - d, with C = (a, b, c) and r = d on sliders; add the catalogue’s sphere with the same centre and radius and it covers this one pixel for pixel.',
};
