// The renderer's shaders: boxes (instanced unit cubes, directional shading, hatching for
// obstacles, outlines drawn on the faces) and lines (screen-space quads of a set width in pixels, soft-edged, dashed in pixels).
// Written for WebGL2 as well as WebGPU: no storage buffers, no dynamic array indexing, and values
// that must interpolate linearly in screen space are carried multiplied by w.

struct Globals {
    clip_from_world: mat4x4<f32>,
    // xyz: the camera's eye.
    eye: vec4<f32>,
    // xy: the target's size in pixels.
    viewport: vec4<f32>,
    // xyz: the direction towards the light, unit length.
    light: vec4<f32>,
    // x: 1 when the target is not sRGB and the shader must encode its output.
    options: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

fn to_linear(srgb: vec3<f32>) -> vec3<f32> {
    return pow(srgb, vec3<f32>(2.2));
}

fn to_target(linear: vec3<f32>) -> vec3<f32> {
    if globals.options.x > 0.5 {
        return pow(linear, vec3<f32>(1.0 / 2.2));
    }
    return linear;
}

struct BoxOut {
    @builtin(position) clip: vec4<f32>,
    // The box's colour and its outline's, in linear light (converted once per vertex, not per
    // fragment: a software rasteriser pays for every pow).
    @location(0) @interpolate(flat) colour: vec4<f32>,
    @location(1) world: vec3<f32>,
    // Where in the box the fragment is: each coordinate -1 to 1 across it. The face a fragment
    // is on, and so its normal, is the coordinate at 1 or -1 (a box's corners are shared by its
    // faces, so they carry no normal).
    @location(2) local: vec3<f32>,
    @location(3) @interpolate(flat) outline: vec4<f32>,
    // x: shading, y: outline width in pixels, z: dash length in pixels.
    @location(4) @interpolate(flat) style: vec3<f32>,
};

@vertex
fn box_vertex(
    @location(0) corner: vec3<f32>,
    @location(2) centre: vec3<f32>,
    @location(3) size: vec3<f32>,
    @location(4) colour: vec4<f32>,
    @location(5) style: vec4<f32>,
    @location(6) outline: vec4<f32>,
) -> BoxOut {
    var out: BoxOut;
    let world = centre + corner * size;
    out.clip = globals.clip_from_world * vec4<f32>(world, 1.0);
    out.colour = vec4<f32>(to_linear(colour.rgb), colour.a);
    out.world = world;
    out.local = corner * 2.0;
    out.outline = vec4<f32>(to_linear(outline.rgb), outline.a);
    out.style = style.xyz;
    return out;
}

@fragment
fn box_fragment(in: BoxOut) -> @location(0) vec4<f32> {
    // How much the box coordinates change per pixel (taken before any branch: derivatives need
    // uniform control flow), then the face: the two coordinates across it, as the corners of a
    // face with its own vertices would give them.
    let per_pixel_3 = max(fwidth(in.local), vec3<f32>(1e-6));
    let a = abs(in.local);
    var face = in.local.xy;
    var per_pixel = per_pixel_3.xy;
    var normal = vec3<f32>(0.0, 0.0, sign(in.local.z));
    if a.x >= a.y && a.x >= a.z {
        face = in.local.yz;
        per_pixel = per_pixel_3.yz;
        normal = vec3<f32>(sign(in.local.x), 0.0, 0.0);
    } else if a.y >= a.z {
        face = in.local.zx;
        per_pixel = per_pixel_3.zx;
        normal = vec3<f32>(0.0, sign(in.local.y), 0.0);
    }
    // How far the fragment is from its face's nearest edge, in pixels, and how far along that
    // edge (for dashes).
    let to_edge = (vec2<f32>(1.0) - abs(face)) / per_pixel;
    let edge = min(to_edge.x, to_edge.y);
    let along = select(face.x / per_pixel.x, face.y / per_pixel.y, to_edge.x < to_edge.y);

    var base = in.colour.rgb;
    // Ambient plus one directional light; faces turned away keep the ambient part.
    var light = 0.55 + 0.45 * max(dot(normal, globals.light.xyz), 0.0);
    let shading = in.style.x;
    if shading > 1.5 {
        // The floor: lit evenly.
        light = 1.0;
    } else if shading > 0.5 {
        // Obstacles: diagonal stripes, so they read as fixed clutter without their colour.
        let stripe = fract((in.world.x + in.world.y + in.world.z) / 0.1);
        if stripe < 0.5 {
            base = base * 0.6;
        }
    }
    var colour = vec4<f32>(base * light, in.colour.a);

    // A thick outline never covers more than a fifth of a small face, so its colour still shows.
    let face_pixels = 2.0 / max(per_pixel.x, per_pixel.y);
    let width = min(in.style.y, max(1.0, 0.2 * face_pixels));
    let dash = in.style.z;
    var coverage = clamp(width + 0.5 - edge, 0.0, 1.0);
    if width <= 0.0 || (dash > 0.0 && fract(along / (2.0 * dash)) > 0.5) {
        coverage = 0.0;
    }
    colour = mix(colour, in.outline, coverage);
    return vec4<f32>(to_target(colour.rgb), colour.a);
}

struct LineOut {
    @builtin(position) clip: vec4<f32>,
    // Already as the target takes it (sRGB in, sRGB out, or linear for an sRGB target).
    @location(0) @interpolate(flat) colour: vec4<f32>,
    // Pixels along the segment and across it from its middle, times w (see the header).
    @location(1) along_w: f32,
    @location(2) across_w: f32,
    @location(3) w: f32,
    @location(4) @interpolate(flat) half_width: f32,
    @location(5) @interpolate(flat) dash: f32,
};

@vertex
fn line_vertex(
    @builtin(vertex_index) vertex_index: u32,
    @location(0) a: vec3<f32>,
    @location(1) width: f32,
    @location(2) b: vec3<f32>,
    @location(3) dash: f32,
    @location(4) colour: vec4<f32>,
) -> LineOut {
    var out: LineOut;
    // Each segment is six vertices of its own.
    let vertex = vertex_index % 6u;
    // Two triangles: vertices 0..6 are (end, side) = (a,-) (b,-) (b,+) (a,-) (b,+) (a,+).
    let at_b = vertex == 1u || vertex == 2u || vertex == 4u;
    let end = select(0.0, 1.0, at_b);
    let side = select(-1.0, 1.0, vertex == 2u || vertex == 4u || vertex == 5u);

    // Pulled a little towards the eye, so an outline wins the depth test against its own faces.
    let eye = globals.eye.xyz;
    var ca = globals.clip_from_world * vec4<f32>(mix(a, eye, 0.002), 1.0);
    var cb = globals.clip_from_world * vec4<f32>(mix(b, eye, 0.002), 1.0);
    // Clipped to the near plane (z = 0 in clip space), so a segment passing the camera keeps the
    // part in front of it.
    if ca.z < 0.0 && cb.z < 0.0 {
        out.clip = vec4<f32>(0.0, 0.0, -1.0, 1.0);
        return out;
    }
    if ca.z < 0.0 {
        ca = mix(ca, cb, (0.0 - ca.z) / (cb.z - ca.z) + 1e-4);
    }
    if cb.z < 0.0 {
        cb = mix(cb, ca, (0.0 - cb.z) / (ca.z - cb.z) + 1e-4);
    }
    let half_viewport = globals.viewport.xy * 0.5;
    let sa = ca.xy / ca.w * half_viewport;
    let sb = cb.xy / cb.w * half_viewport;
    let delta = sb - sa;
    let length_px = length(delta);
    var direction = vec2<f32>(1.0, 0.0);
    if length_px > 1e-4 {
        direction = delta / length_px;
    }
    let normal = vec2<f32>(-direction.y, direction.x);
    // Half the width, and a pixel more for the soft edge; the ends are extended as much.
    let reach = width * 0.5 + 1.0;
    var clip = select(ca, cb, at_b);
    let offset = normal * side * reach + direction * (end * 2.0 - 1.0) * reach;
    clip = vec4<f32>(clip.xy + offset / half_viewport * clip.w, clip.zw);
    out.clip = clip;
    out.colour = vec4<f32>(to_target(to_linear(colour.rgb)), colour.a);
    out.along_w = (end * length_px + (end * 2.0 - 1.0) * reach) * clip.w;
    out.across_w = side * reach * clip.w;
    out.w = clip.w;
    out.half_width = width * 0.5;
    out.dash = dash;
    return out;
}

@fragment
fn line_fragment(in: LineOut) -> @location(0) vec4<f32> {
    let across = abs(in.across_w / in.w);
    let along = in.along_w / in.w;
    if in.dash > 0.0 && fract(along / (2.0 * in.dash)) > 0.5 {
        discard;
    }
    let coverage = clamp(in.half_width + 0.5 - across, 0.0, 1.0);
    if coverage <= 0.0 {
        discard;
    }
    return vec4<f32>(in.colour.rgb, in.colour.a * coverage);
}
