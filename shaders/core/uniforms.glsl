// The view, the camera, the marching settings and the look: uniforms, so no slider recompiles.
// uViewportOrigin lets a pass draw into part of the canvas (the compare view's quarters).
uniform vec2 uResolution;
// 0, but not a constant the compiler can see: a loop from it is not unrolled, so the scene's
// code inside it is compiled once, not once a turn (the view's size is a uniform in every program).
#define LOOP_FROM_ZERO min(int(uResolution.x), 0)
uniform vec2 uViewportOrigin;
uniform vec3 uCameraPosition;
uniform vec3 uCameraForward;
uniform vec3 uCameraRight;
uniform vec3 uCameraUp;
uniform float uFocal;

uniform int uIterations;
uniform float uThreshold;
uniform float uZfar;
uniform float uRelaxation;

uniform vec3 uBackground;
uniform vec3 uLight;
uniform float uFog;
// 1 where the canvas's background is see-through (?embed&transparent): the image pass writes alpha.
uniform float uTransparent;
