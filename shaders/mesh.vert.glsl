// A 3D model inside its widget's rectangle: object space -> world (the model's turn), then a perspective camera
// on the +z axis looking along -z, as the viewer looks at the screen.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uObjectToWorld;
uniform mat3 uNormalToWorld;
uniform mat4 uWorldToClip;

out vec3 vWorldPosition;
out vec3 vWorldNormal;

void main() {
    vec4 world = uObjectToWorld * vec4(aPosition, 1.0);
    vWorldPosition = world.xyz;
    vWorldNormal = uNormalToWorld * aNormal;
    gl_Position = uWorldToClip * world;
}
