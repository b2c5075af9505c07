# The bad-input corpus: every case is a scene (plus files) and a mimika command line, and the message
# fragments its stderr must contain. tests/test_bad_inputs.py runs them all (in-process; a few as real
# subprocesses) and checks the exit status (2 unless 'exit' says otherwise) and that no traceback is printed.
#
#   scene:   the scene text; or {replace: [[old, new], ...], append: text} applied to tests.helpers.GRID_SCENE;
#            absent: GRID_SCENE itself (lines: 1 mesh, 5 rect, 9 tri, 13 overlap; appended text starts at 16)
#   files:   name -> text, or "@name" for a file in bad_inputs/files/; grid.obj (the 21x21 test grid) is
#            generated unless a case names its own
#   args:    the command line; {scene} is the scene path, {tmp} the case's folder (default: check {scene})
#   expect:  fragments that must all appear in stderr
#   subprocess: true runs it as `python -m game …` to prove the real exit status

mesh_only: &mesh_only "mesh:\n  obj: grid.obj\n"
render: &render [render, "{scene}", --out, "{tmp}/out.png", --size, 32x32, --samples, "0", --no-plugins]
library: &library
  append: |
    action_units:
      AU1: {name: brow raiser, muscles: {rect: 1}}
    expressions:
      surprise: {AU1: 1}

cases:
  # --- the scene file: YAML itself ---------------------------------------------------------------------------
  - id: yaml_unclosed_bracket
    scene: {replace: [["    shape: triangle", "    shape: [triangle"]]}
    expect: ["scene.yaml:11:", "YAML syntax error"]
    subprocess: true
  - id: yaml_tab_indent
    scene: "@tab_indent.yaml"
    expect: ["scene.yaml:2:", "YAML syntax error", "tab"]
  - id: yaml_duplicate_key
    scene: {replace: [["  obj: grid.obj\n", "  obj: grid.obj\n  obj: other.obj\n"]]}
    expect: ["scene.yaml:3:", "duplicate key 'obj'"]
  - id: yaml_control_character
    scene: "mesh:\n  obj: gr\x07id.obj\n"
    expect: ["scene.yaml:2:", "control character #x0007 is not allowed"]
  - id: yaml_two_documents
    scene: "mesh: {obj: grid.obj}\n---\nmesh: {obj: grid.obj}\n"
    expect: ["scene.yaml:2:", "YAML syntax error", "another document"]
  - id: yaml_python_object_tag
    scene: "@python_tag.yaml"
    expect: ["scene.yaml:2:", "tags are not allowed in scene files"]
  - id: yaml_python_name_tag
    scene: "@python_name.yaml"
    expect: ["scene.yaml:2:", "tags are not allowed"]
  - id: yaml_key_not_text
    scene: "mesh: {obj: grid.obj}\n1.5: x\n"
    expect: ["scene.yaml:2:", "mapping keys must be text, got 1.5"]
  - id: yaml_not_utf8
    scene: "@latin1.yaml"
    expect: ["scene.yaml:", "cannot read file", "utf-8"]
  - id: scene_empty
    scene: ""
    expect: ["scene.yaml:1:", "the scene file is empty"]
  - id: scene_is_a_list
    scene: "- mesh\n- zones\n"
    expect: ["scene.yaml:1:", "the scene must be a mapping, got a list"]
  - id: scene_missing
    args: [check, "{tmp}/nowhere.yaml"]
    expect: ["nowhere.yaml: file not found"]
  - id: scene_is_a_folder
    args: [check, "{tmp}"]
    expect: ["cannot read file"]

  # --- the scene file: types and values ---------------------------------------------------------------------
  - id: type_rate_text
    scene: {replace: [["  - name: rect\n", "  - name: rect\n    rate: fast\n"]]}
    expect: ["scene.yaml:6:", "'rate' must be a number, got 'fast'"]
  - id: type_exponent_without_dot
    scene: {replace: [["  - name: rect\n", "  - name: rect\n    rate: 1e3\n"]]}
    expect: ["scene.yaml:6:", "YAML reads '1e3' as text", "1.0e3"]
  - id: type_rate_nan
    scene: {replace: [["  - name: rect\n", "  - name: rect\n    rate: .nan\n"]]}
    expect: ["scene.yaml:6:", "'rate' must be a finite number"]
  - id: type_rate_negative
    scene: {replace: [["  - name: rect\n", "  - name: rect\n    rate: -2\n"]]}
    expect: ["scene.yaml:6:", "'rate' must be greater than 0"]
  - id: type_mesh_is_text
    scene: "mesh: grid.obj\n"
    expect: ["scene.yaml:1:", "'mesh' must be a mapping, got 'grid.obj'"]
  - id: type_zones_is_mapping
    scene: "mesh:\n  obj: grid.obj\nzones:\n  rect: {shape: rectangle}\n"
    expect: ["scene.yaml:3:", "'zones' must be a list, got a mapping"]
  - id: type_keys_is_text
    scene: {replace: [["keys: {increase: Q, decrease: A}", "keys: Q"]]}
    expect: ["scene.yaml:8:", "'keys' must be a mapping, got 'Q'"]
  - id: type_slide_not_bool
    scene: {replace: [["    shape: triangle\n", "    shape: triangle\n    slide: maybe\n"]]}
    expect: ["scene.yaml:11:", "'slide' must be true or false"]
  - id: type_root_not_integer
    scene: {replace: [["    shape: triangle\n", "    shape: triangle\n    root: 1.5\n"]]}
    expect: ["scene.yaml:11:", "'root' must be an integer"]
  - id: type_corner_count
    scene: {replace: [["[0.8, -0.7, -0.2]]", "[0.8, -0.7, -0.2], [1, 1, 1], [0, 0, 0]]"]]}
    expect: ["scene.yaml:11:", "'corners' must have 3 or 4 points, got 5"]
  - id: type_name_not_text
    scene: {replace: [["- name: rect", "- name: 5"]]}
    expect: ["scene.yaml:5:", "'name' must be a non-empty text"]
  - id: camera_pitch_out_of_range
    scene: {append: "camera: {pitch: 120}\n"}
    expect: ["scene.yaml:16:", "'pitch' must be between -89 and 89"]
  - id: value_outside_range
    scene: {replace: [["  - name: rect\n", "  - name: rect\n    value: 5\n"]]}
    expect: ["scene.yaml:6:", "'value' 5.0 is outside the range [-1.0, 1.0]"]
  - id: up_equals_front
    scene: {replace: [["  select: [front]\n", "  select: [front]\n  up: +z\n"]]}
    expect: ["scene.yaml:", "'up' (+z) and 'front' (+z) must be different, perpendicular axes"]
  - id: axis_name_invalid
    scene: {replace: [["  select: [front]\n", "  select: [front]\n  up: y\n"]]}
    expect: ["scene.yaml:4:", "'up' must be one of", "did you mean '+y'"]
  - id: target_unknown_landmark
    args: [*render, --target, nose]
    expect: ["--target: 'nose' is no landmark of the scene", "no landmarks file"]
  - id: target_two_numbers
    args: [*render, --target, "1,2"]
    expect: ["--target: expected a landmark name or X,Y,Z, got '1,2'"]
  - id: distance_out_of_range
    args: [*render, --distance, "0"]
    expect: ["--distance: must be between 0.05 and 20, got 0"]
  - id: units_unknown
    scene: {replace: [["  select: [front]\n", "  select: [front]\n  units: furlong\n"]]}
    expect: ["scene.yaml:4:", "'units' must be one of mm, cm, dm, m, in, ft; got 'furlong'"]
  - id: units_misspelt
    scene: {replace: [["  select: [front]\n", "  select: [front]\n  units: cms\n"]]}
    expect: ["scene.yaml:4:", "'units' must be one of", "did you mean 'cm'"]
  - id: range_reversed
    scene: {replace: [["  - name: rect\n", "  - name: rect\n    range: [1, -1]\n"]]}
    expect: ["scene.yaml:6:", "'range' is reversed or empty: low 1.0 must be less than high -1.0"]
  - id: range_empty
    scene: {replace: [["  - name: rect\n", "  - name: rect\n    range: [0.5, 0.5]\n"]]}
    expect: ["scene.yaml:6:", "reversed or empty"]
  - id: system_without_class
    scene: {append: "systems: [my_plugin]\n"}
    expect: ["scene.yaml:16:", "system 'my_plugin' must be written as 'module:Class'"]

  # --- the scene file: unknown keys and names (with did-you-mean) -------------------------------------------
  - id: unknown_top_key
    scene: {replace: [["zones:", "zone:"]]}
    expect: ["scene.yaml:4:", "unknown key 'zone' in the scene (did you mean 'zones'?)"]
    subprocess: true
  - id: unknown_zone_key
    scene: {replace: [["  - name: rect\n", "  - name: rect\n    colour: red\n"]]}
    expect: ["scene.yaml:6:", "unknown key 'colour' in zone 'rect'", "allowed:"]
  - id: unknown_key_keyz
    scene: {replace: [["    keys: {increase: Q", "    keyz: {increase: Q"]]}
    expect: ["scene.yaml:8:", "did you mean 'keys'"]
  - id: unknown_mesh_key
    scene: {replace: [["  obj: grid.obj", "  obj: grid.obj\n  objs: [front]"]]}
    expect: ["scene.yaml:3:", "unknown key 'objs' in 'mesh'"]
  - id: unknown_camera_key
    scene: {append: "camera: {yaww: 10}\n"}
    expect: ["scene.yaml:16:", "unknown key 'yaww' in 'camera' (did you mean 'yaw'?)"]
  - id: unknown_shape
    scene: {replace: [["    shape: triangle", "    shape: trianlge"]]}
    expect: ["scene.yaml:10:", "unknown shape 'trianlge' (did you mean 'triangle'?)"]
  - id: unknown_muscle_type
    scene: {append: "muscles:\n  - {name: m, type: lineer, attachment: [0, 0, -1], insertion: [0, 0.5, 0.3]}\n"}
    expect: ["scene.yaml:17:", "unknown type 'lineer' (did you mean 'linear'?)"]
  - id: unknown_select_object
    scene: {replace: [["  select: [front]", "  select: [fronts]"]]}
    expect: ["scene.yaml:3:", "names object 'fronts'", "did you mean 'front'"]
  - id: unknown_zone_objects
    scene: {replace: [["  - name: rect\n", "  - name: rect\n    objects: [frnt]\n"]]}
    expect: ["scene.yaml:6:", "'objects' names 'frnt', but the OBJ has: front, back", "did you mean 'front'"]
  - id: unknown_landmark
    scene: {replace: [["mesh:\n", "landmarks: marks.yaml\nmesh:\n"], ["[-0.5, 0.8, 0.6]]", "top_lft]"]]}
    files: {marks.yaml: "top_left: [-0.5, 0.8, 0.6]\n"}
    expect: ["scene.yaml:8:", "unknown landmark 'top_lft' (did you mean 'top_left'?)"]
  - id: duplicate_name
    scene: {replace: [["- name: overlap", "- name: tri"]]}
    expect: ["scene.yaml:13:", "duplicate name 'tri' (first used on line 9)"]

  # --- key bindings ---------------------------------------------------------------------------------------------
  - id: keys_clash_with_each_other
    scene: {replace: [["decrease: F}", "decrease: Q}"]]}
    expect: ["scene.yaml:12:", "key Q is already bound to 'rect' (increase)"]
  - id: keys_clash_within_a_zone
    scene: {replace: [["keys: {increase: Q, decrease: A}", "keys: {increase: Q, decrease: q}"]]}
    expect: ["scene.yaml:8:", "key Q is already bound to 'rect' (increase)"]
  - id: keys_clash_with_builtin
    scene: {replace: [["increase: Q,", "increase: X,"]]}
    expect: ["scene.yaml:8:", "key X is already bound to the editor (reset to the neutral face)"]
  - id: keys_clash_with_builtin_home
    scene: {replace: [["increase: R,", "increase: home,"]]}
    expect: ["scene.yaml:12:", "key HOME is already bound to the editor"]
  - id: key_name_invalid
    scene: {replace: [["decrease: F}", "decrease: QQ}"]]}
    expect: ["scene.yaml:12:", "'QQ' is not a key name"]

  # --- landmarks and FACS libraries -------------------------------------------------------------------------
  - id: landmarks_missing
    scene: {replace: [["mesh:\n", "landmarks: marks.yaml\nmesh:\n"]]}
    expect: ["scene.yaml:1:", "landmarks file", "marks.yaml' not found"]
  - id: landmark_nan
    scene: {replace: [["mesh:\n", "landmarks: marks.yaml\nmesh:\n"]]}
    files: {marks.yaml: "top: [0, .nan, 0]\n"}
    expect: ["marks.yaml:1:", "landmark 'top' must be finite"]
  - id: landmark_number_used_as_point
    scene: {replace: [["mesh:\n", "landmarks: marks.yaml\nmesh:\n"], ["[-0.5, 0.8, 0.6]]", "scale]"]]}
    files: {marks.yaml: "scale: 2\n"}
    expect: ["scene.yaml:8:", "landmark 'scale' is a number; a point [x, y, z] is needed here"]
  - id: action_unit_unknown_muscle
    scene: {append: "action_units:\n  AU1: {muscles: {rectt: 1}}\n"}
    expect: ["scene.yaml:17:", "'AU1' names 'rectt', which is no zone or muscle", "did you mean 'rect'"]
  - id: expression_includes_itself
    scene: {append: "expressions:\n  loop: {loop: 1}\n"}
    expect: ["scene.yaml:17:", "expression 'loop' includes itself"]
  - id: expression_intensity_inf
    scene: {append: "expressions:\n  big: {rect: .inf}\n"}
    expect: ["scene.yaml:17:", "the intensity of 'rect' in expression 'big' must be a number (not inf or NaN)"]

  # --- OBJ, MTL, textures -----------------------------------------------------------------------------------
  - id: obj_missing
    scene: {replace: [["  obj: grid.obj", "  obj: missing.obj"]]}
    expect: ["scene.yaml:2:", "missing.obj' not found"]
  - id: obj_is_a_folder
    scene: {replace: [["  obj: grid.obj", "  obj: ."]]}
    expect: ["scene.yaml:2:", "is a folder, not a file"]
  - id: obj_name_with_nul
    scene: "mesh:\n  obj: \"grid\\0.obj\"\n"
    expect: ["scene.yaml:2:", "'obj' path", "cannot be used"]
  - id: obj_empty
    scene: *mesh_only
    files: {grid.obj: ""}
    expect: ["grid.obj: OBJ file has no faces (expected 'v' and 'f' lines)"]
  - id: obj_vertices_only
    scene: *mesh_only
    files: {grid.obj: "v 0 0 0\nv 1 0 0\nv 0 1 0\n"}
    expect: ["grid.obj: OBJ file has no faces"]
  - id: obj_nan_coordinate
    scene: *mesh_only
    files: {grid.obj: "@nan.obj"}
    expect: ["grid.obj:3:", "'v' has a NaN or infinite coordinate: 1 nan 0"]
    subprocess: true
  - id: obj_inf_coordinate
    scene: *mesh_only
    files: {grid.obj: "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n"}
    expect: ["grid.obj:2:", "NaN or infinite coordinate"]
  - id: obj_huge_coordinate
    scene: *mesh_only
    files: {grid.obj: "v 0 0 0\nv 1e300 0 0\nv 0 1 0\nf 1 2 3\n"}
    expect: ["grid.obj:2:", "'v' has a value beyond", "check the file's units"]
  - id: obj_vertex_two_numbers
    scene: *mesh_only
    files: {grid.obj: "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"}
    expect: ["grid.obj:1:", "'v' needs 3 numbers, got 2"]
  - id: obj_vertex_not_a_number
    scene: *mesh_only
    files: {grid.obj: "v 0 0 zero\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"}
    expect: ["grid.obj:1:", "'v' has a value that is not a number"]
  - id: obj_texcoord_not_a_number
    scene: *mesh_only
    files: {grid.obj: "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 half\nf 1/1 2/1 3/1\n"}
    expect: ["grid.obj:4:", "'vt' has a value that is not a number"]
  - id: obj_texcoord_nan
    scene: *mesh_only
    files: {grid.obj: "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 nan\nf 1/1 2/1 3/1\n"}
    expect: ["grid.obj:4:", "'vt' has a NaN or infinite coordinate"]
  - id: obj_face_missing_vertex
    scene: *mesh_only
    files: {grid.obj: "@missing_vertex.obj"}
    expect: ["grid.obj:6:", "face refers to vertex 9, but the file has 4 vertices"]
  - id: obj_face_vertex_zero
    scene: *mesh_only
    files: {grid.obj: "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"}
    expect: ["grid.obj:4:", "face refers to vertex 0"]
  - id: obj_face_missing_texcoord
    scene: *mesh_only
    files: {grid.obj: "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/5 3/1\n"}
    expect: ["grid.obj:5:", "face refers to texture coordinate 5, but the file has 1"]
  - id: obj_face_two_corners
    scene: *mesh_only
    files: {grid.obj: "@two_corner_face.obj"}
    expect: ["grid.obj:4:", "a face needs at least 3 vertices, got 2"]
  - id: obj_face_malformed
    scene: *mesh_only
    files: {grid.obj: "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/a 2 3\n"}
    expect: ["grid.obj:4:", "face vertex '1/a' is not of the form v, v/vt or v/vt/vn"]
  - id: obj_all_faces_degenerate
    scene: *mesh_only
    files: {grid.obj: "@degenerate.obj"}
    expect: ["grid.obj: OBJ file has no faces"]
  - id: obj_all_vertices_coincide
    scene: *mesh_only
    files: {grid.obj: "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n"}
    expect: ["grid.obj: the drawn mesh has no extent"]
  - id: obj_draw_nothing
    scene: {replace: [["  select: [front]\n", "  draw: []\n  select: [front]\n"]]}
    expect: ["scene.yaml:3:", "nothing to draw"]
  - id: mtl_colour_nan
    scene: *mesh_only
    files: {grid.obj: "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n", a.mtl: "newmtl m\nKd nan 0 0\n"}
    expect: ["a.mtl:2:", "'Kd' has a NaN or infinite coordinate"]
  - id: mtl_shininess_not_a_number
    scene: *mesh_only
    files: {grid.obj: "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n", a.mtl: "newmtl m\nNs shiny\n"}
    expect: ["a.mtl:2:", "'Ns' has a value that is not a number"]
  - id: mtl_missing_is_a_warning
    scene: *mesh_only
    files: {grid.obj: "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"}
    expect: ["warning:", "grid.obj:1: material library 'gone.mtl' not found; using flat colours"]
    exit: 0
  - id: texture_missing_is_a_warning
    scene: *mesh_only
    files: {grid.obj: "@textured.obj", textured.mtl: "@textured.mtl"}
    expect: ["warning:", "textured.mtl:3: texture 'skin.png' not found; using a flat material"]
    exit: 0

  # --- zones and muscles against the mesh -------------------------------------------------------------------
  - id: zone_corners_collinear
    scene: {replace: [["[0.8, -0.7, -0.2]]", "[1.6, 0.5, -0.2]]"]]}
    expect: ["scene.yaml:11:", "collinear or coincide"]
  - id: zone_selects_nothing
    scene: {replace: [["[[-0.5, 0.2, -0.2], [0.5, 0.2, -0.2], [0.5, 0.8, 0.6], [-0.5, 0.8, 0.6]]",
                       "[[5, 5, -0.2], [6, 5, -0.2], [6, 6, 0.6], [5, 6, 0.6]]"]]}
    expect: ["scene.yaml:5:", "the zone selects no vertex of the mesh"]
  - id: zone_behind_the_mesh
    scene: {replace: [["[[-0.5, 0.2, -0.2], [0.5, 0.2, -0.2], [0.5, 0.8, 0.6], [-0.5, 0.8, 0.6]]",
                       "[[-0.5, 0.2, 5], [0.5, 0.2, 5], [0.5, 0.8, 6], [-0.5, 0.8, 6]]"]]}
    expect: ["scene.yaml:5:", "selects no vertex"]
  - id: zone_corners_and_object
    scene: {replace: [["    shape: triangle\n", "    shape: triangle\n    object: back\n"]]}
    expect: ["scene.yaml:9:", "a zone needs exactly one of 'corners' or 'object'"]
  - id: zone_object_not_in_obj
    scene: {replace: [["    corners: [[0.0, -0.3, 0.6], [0.8, 0.1, -0.2], [0.8, -0.7, -0.2]]", "    object: flat_tri"]]}
    expect: ["scene.yaml:11:", "the OBJ has no object 'flat_tri' to use as zone corners"]
  - id: muscle_outside_the_mesh
    scene: {append: "muscles:\n  - {name: m, type: linear, attachment: [10, 10, 10], insertion: [10, 11, 10]}\n"}
    expect: ["scene.yaml:17:", "the muscle moves no vertex of the mesh"]
  - id: muscle_ends_coincide
    scene: {append: "muscles:\n  - {name: m, type: linear, attachment: [0, 0, 0], insertion: [0, 0, 0]}\n"}
    expect: ["scene.yaml:17:", "attachment and insertion coincide"]
  - id: muscle_falloff_reversed
    scene: {append: "muscles:\n  - {name: m, type: linear, attachment: [0, 0, -1], insertion: [0, 0.5, 0.3],\n     falloff_start: 0.5, falloff_end: 0.4}\n"}
    expect: ["scene.yaml:", "falloff needs 0 < falloff_start < falloff_end, got 0.5 and 0.4"]
  - id: jaw_axis_zero
    scene: {append: "muscles:\n  - {name: jaw, type: jaw, pivot: [0, 0, -1], mouth: [0, 0, 0.3], axis: [0, 0, 0]}\n"}
    expect: ["scene.yaml:17:", "'axis' must not be zero"]
  - id: muscle_missing_required
    scene: {append: "muscles:\n  - {name: m, type: linear, attachment: [0, 0, -1]}\n"}
    expect: ["scene.yaml:17:", "is missing the required key 'insertion'"]
  - id: camera_target_unknown_landmark
    scene: {append: "camera: {target: nose_tip}\n"}
    expect: ["scene.yaml:16:", "unknown landmark 'nose_tip'"]

  # --- command-line options ---------------------------------------------------------------------------------
  - id: size_zero
    args: [*render, --size, "0x0"]
    expect: ["--size: width and height must be between 16 and 8192 pixels, got '0x0'"]
  - id: size_huge
    args: [*render, --size, 100000x100000]
    expect: ["--size: width and height must be between 16 and 8192"]
  - id: size_banana
    args: [*render, --size, banana]
    expect: ["--size: expected WIDTHxHEIGHT such as 800x600, got 'banana'"]
    subprocess: true
  - id: size_three_numbers
    args: [*render, --size, 16x16x16]
    expect: ["--size: expected WIDTHxHEIGHT"]
  - id: yaw_nan
    args: [*render, --yaw, nan]
    expect: ["--yaw: expected a finite number, got 'nan'"]
  - id: yaw_inf
    args: [*render, --yaw, inf]
    expect: ["--yaw: expected a finite number"]
  - id: yaw_text
    args: [*render, --yaw, left]
    expect: ["--yaw: expected a number, got 'left'"]
  - id: pitch_out_of_range
    args: [*render, --pitch, "120"]
    expect: ["--pitch: must be between -89 and 89, got 120"]
  - id: frames_zero
    args: [*render, --frames, "0"]
    expect: ["--frames: must be between 1 and 100000"]
  - id: frames_not_integer
    args: [*render, --frames, many]
    expect: ["argument --frames: invalid int value: 'many'"]
  - id: mode_unknown
    args: [*render, --mode, shiny]
    expect: ["argument --mode: invalid choice: 'shiny'"]
  - id: set_unknown_name
    args: [*render, --set, nose=1]
    expect: ["--set: the scene has no zone or muscle named 'nose'", "it has: rect, tri, overlap"]
  - id: set_near_name
    args: [*render, --set, rekt=0.5]
    expect: ["--set: the scene has no zone or muscle named 'rekt' (did you mean 'rect'?)"]
  - id: set_without_value
    args: [*render, --set, rect]
    expect: ["--set: expected NAME=VALUE, got 'rect'"]
  - id: set_outside_range
    args: [*render, --set, rect=7]
    expect: ["--set: 7 is outside the range [-1, 1] of 'rect'"]
  - id: set_nan
    args: [*render, --set, rect=nan]
    expect: ["--set rect: expected a finite number"]
  - id: expression_unknown
    scene: *library
    args: [*render, --expression, suprise]
    expect: ["--expression: unknown expression 'suprise' (did you mean 'surprise'?)"]
  - id: expression_none_in_scene
    args: [*render, --expression, joy]
    expect: ["--expression: unknown expression 'joy'", "the scene has no 'expressions'"]
  - id: au_unknown
    scene: *library
    args: [*render, --au, AU2]
    expect: ["--au: unknown action unit 'AU2'", "known: AU1"]
  - id: au_intensity_nan
    scene: *library
    args: [*render, --au, AU1=nan]
    expect: ["--au AU1: expected a finite number, got 'nan'"]
  - id: au_intensity_text
    scene: *library
    args: [*render, --au, AU1=lots]
    expect: ["--au AU1: expected a number, got 'lots'"]
  - id: out_wrong_suffix
    args: [render, "{scene}", --out, "{tmp}/x.bmp"]
    expect: ["--out: the file name must end in .png, .jpg, .jpeg"]
  - id: out_folder_missing
    args: [render, "{scene}", --out, "{tmp}/no/such/x.png"]
    expect: ["--out: folder", "does not exist"]
  - id: out_is_a_folder
    files: {out.png/keep: ""}
    args: [*render]
    expect: ["--out: cannot write", "out.png"]
  - id: unknown_command
    args: [frobnicate]
    expect: ["invalid choice: 'frobnicate'"]

  # --- the editor: a scene error at startup is printed before any window opens ------------------------------
  - id: edit_scene_error
    scene: {replace: [["    shape: triangle", "    shape: trianlge"]]}
    args: [edit, "{scene}"]
    expect: ["scene.yaml:10:", "unknown shape 'trianlge'"]
  - id: edit_missing_obj
    scene: {replace: [["  obj: grid.obj", "  obj: missing.obj"]]}
    args: [edit, "{scene}"]
    expect: ["scene.yaml:2:", "not found"]
  - id: edit_size_banana
    args: [edit, "{scene}", --size, banana]
    expect: ["--size: expected WIDTHxHEIGHT"]
