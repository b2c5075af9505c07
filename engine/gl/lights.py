"""The light rig shaders/face.frag shades with: key, fill and rim lights over an ambient term (no GL here, so
code that only describes lights need not load it)."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

Vec3 = tuple[float, float, float]

KEY_INTENSITY = 0.62  # the editor's key: its highlight's strength, 0.8, is scaled by intensity / this
GAMMA = 1.1  # face.frag writes pow(colour, 1 / GAMMA): a gain g on what it writes is g ** GAMMA on every light


def unit(v: Vec3) -> Vec3:
    """``v`` at unit length, in float32 as the shader's ``normalize`` of a constant folds it (x · 1/sqrt(x·x)),
    so the editor's lights give the same pixels as when they were constants of face.frag."""
    x = np.asarray(v, dtype=np.float32)
    inv = np.float32(1.0) / np.sqrt(np.float32(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]))
    y = x * inv
    return float(y[0]), float(y[1]), float(y[2])


@dataclass(frozen=True)
class Light:
    """One light of the rig: ``direction`` toward the light in view space (x right, y up, z toward the camera;
    normalised on the way to the shader), its RGB ``colour`` and ``intensity`` (0: off)."""

    direction: Vec3
    colour: Vec3 = (1.0, 1.0, 1.0)
    intensity: float = 1.0


@dataclass(frozen=True)
class LightRig:
    """A key (wrapped diffuse and the specular highlight), a fill (plain diffuse) and a rim (a grazing edge
    light), over an ambient term, as shaders/face.frag applies them."""

    key: Light
    fill: Light
    rim: Light
    ambient: Vec3 = (0.16, 0.16, 0.16)

    def uniforms(self) -> dict[str, Vec3 | float]:
        """face.frag's light uniforms: name -> vec3 (a tuple) or float."""
        k, f, r = self.key, self.fill, self.rim
        spec = 0.8 * (k.intensity / KEY_INTENSITY)  # exactly 0.8 for the editor's key
        return {"u_key_dir": unit(k.direction), "u_key_colour": k.colour, "u_key_intensity": float(k.intensity),
                "u_key_specular": (k.colour[0] * spec, k.colour[1] * spec, k.colour[2] * spec),
                "u_fill_dir": unit(f.direction), "u_fill_colour": f.colour, "u_fill_intensity": float(f.intensity),
                "u_rim_dir": unit(r.direction),
                "u_rim_colour": (r.colour[0] * r.intensity, r.colour[1] * r.intensity, r.colour[2] * r.intensity),
                "u_ambient": self.ambient}

    def exposed(self, gain: Vec3) -> LightRig:
        """This rig with every colour scaled so the shader's output is ``gain`` (per channel) times this rig's:
        a camera's exposure and white balance applied in the draw itself, at no cost per pixel (the lit colour is
        linear in the lights' colours and the ambient, and the gamma is a power)."""
        g = tuple(float(x) ** GAMMA for x in gain)

        def scaled(c: Vec3) -> Vec3:
            return (c[0] * g[0], c[1] * g[1], c[2] * g[2])

        return LightRig(key=replace(self.key, colour=scaled(self.key.colour)),
                        fill=replace(self.fill, colour=scaled(self.fill.colour)),
                        rim=replace(self.rim, colour=scaled(self.rim.colour)), ambient=scaled(self.ambient))


# The editor's and `mimika render`'s rig (face.frag's constants before the lights became uniforms): a key
# from the upper left, a cool fill from the right, and a rim from behind.
DEFAULT_LIGHTS = LightRig(key=Light((-0.45, 0.55, 0.70), intensity=KEY_INTENSITY),
                          fill=Light((0.65, 0.05, 0.55), (0.92, 0.96, 1.0), 0.22),
                          rim=Light((0.0, 0.4, -1.0), intensity=0.08))
