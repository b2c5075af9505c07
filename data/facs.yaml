# FACS action units and expression presets for mimika (see docs/scene-format.md, "Action units and expressions").
#
# An action unit maps muscle (or zone) names to weights. 'R' and 'L' hold the person's right/left halves, so
# AU12R fires only the right side; 'muscles' holds weights for both sides or midline muscles (a one-sided
# variant fires those at half weight, so AU4R + AU4L = AU4). Every scene that uses this file must define the
# muscles named here (see data/default.yaml, tests/scenes/makehuman.yaml, tests/scenes/ict.yaml).
# Adding an AU or an expression is a YAML edit only.

action_units:
  AU1:
    name: inner brow raiser
    R: {frontalis_inner_R: 1.0}
    L: {frontalis_inner_L: 1.0}
  AU2:
    name: outer brow raiser
    R: {frontalis_outer_R: 1.0}
    L: {frontalis_outer_L: 1.0}
  AU4:  # corrugator and procerus, and the brow tissue they roll over the upper lid (game/rig/standard.py)
    name: brow lowerer
    muscles: {procerus: 0.6}
    R: {corrugator_R: 1.0, brow_pads_R: 1.0}
    L: {corrugator_L: 1.0, brow_pads_L: 1.0}
  AU5:
    name: upper lid raiser
    R: {lid_upper_R: -0.27}
    L: {lid_upper_L: -0.27}
  AU6:  # the orbital orbicularis, the lids, and the cheek tissue it pushes ahead of it (docs/fidelity.md)
    name: cheek raiser
    R: {orbicularis_oculi_R: 0.75, lid_lower_R: 0.47, lid_upper_R: 0.1, cheek_pads_R: 1.0}
    L: {orbicularis_oculi_L: 0.75, lid_lower_L: 0.47, lid_upper_L: 0.1, cheek_pads_L: 1.0}
  AU7:
    name: lid tightener
    R: {lid_lower_R: 0.6, lid_upper_R: 0.05, orbicularis_oculi_R: 0.15}
    L: {lid_lower_L: 0.6, lid_upper_L: 0.05, orbicularis_oculi_L: 0.15}
  AU9:  # the levator nasi and procerus, and the tissue of the sneer they move (game/rig/standard.py: nose_pads)
    name: nose wrinkler
    muscles: {procerus: 0.5}
    R: {levator_nasi_R: 1.0, nose_pads_R: 1.0}
    L: {levator_nasi_L: 1.0, nose_pads_L: 1.0}
  AU10:
    name: upper lip raiser
    R: {levator_labii_R: 1.0, levator_nasi_R: 0.3}
    L: {levator_labii_L: 1.0, levator_nasi_L: 0.3}
  AU11:
    name: nasolabial deepener
    R: {zygomatic_minor_R: 1.0}
    L: {zygomatic_minor_L: 1.0}
  AU12:
    name: lip corner puller
    # the zygomatic lifts the corner, lip_lift the lips and chin with it (ICT's mouthSmile curves the whole mouth),
    # smile_pads the cheek's round over the nasolabial fold (game/rig/standard.py)
    R: {zygomatic_major_R: 1.0, lip_lift_R: 1.0, smile_pads_R: 1.0}
    L: {zygomatic_major_L: 1.0, lip_lift_L: 1.0, smile_pads_L: 1.0}
  AU14:
    name: dimpler
    R: {buccinator_R: 1.0}
    L: {buccinator_L: 1.0}
  AU15:
    name: lip corner depressor
    # the depressor draws the corner down; frown_pads arch the lower lip and bunch the skin below the corner and
    # the chin forward (ICT's mouthFrown, game/rig/standard.py)
    R: {depressor_anguli_R: 1.0, frown_pads_R: 1.0}
    L: {depressor_anguli_L: 1.0, frown_pads_L: 1.0}
  AU16:
    name: lower lip depressor
    muscles: {jaw: 0.025}
    R: {depressor_labii_R: 1.0}
    L: {depressor_labii_L: 1.0}
  AU17:
    name: chin raiser
    muscles: {mentalis: 1.0, zygomatic_minor_R: 0.25, zygomatic_minor_L: 0.25}
  AU18:
    name: lip pucker
    muscles: {lips_pucker: 1.0, orbicularis_oris: 0.4}
  AU20:
    name: lip stretcher
    R: {risorius_R: 1.0}
    L: {risorius_L: 1.0}
  AU22:
    name: lip funneler
    muscles: {lips_pucker: 0.8, orbicularis_oris: 0.57}
    R: {depressor_labii_R: 0.82, levator_labii_R: 0.75}
    L: {depressor_labii_L: 0.82, levator_labii_L: 0.75}
  AU23:
    name: lip tightener
    # the lips pressed flat and thinned (ICT's mouthPress: cosine 0.87, ratio 0.86 on the ICT rig); the
    # orbicularis-oris sphincter this used to fire pouted them forward and narrowed the mouth (0.18)
    R: {lip_press_R: 1.0}
    L: {lip_press_L: 1.0}
  AU24:
    name: lip pressor
    # the lower lip pressed up into the upper one, lips drawn slightly back (ICT's artist mouthPress: cosine 0.79,
    # ratio 0.99 on the ICT rig; the orbicularis-oris pucker this used to fire reached 0.59)
    muscles: {mentalis: 0.57}
    R: {buccinator_R: 0.23}
    L: {buccinator_L: 0.23}
  AU25:
    name: lips part
    # the lower lip drops and the upper one lifts a little: without the levator the depressor dragged the lip
    # corners down (joy's smile lost 0.1 cm at the corner)
    muscles: {lips_part: 0.12}
    R: {depressor_labii_R: 0.4, levator_labii_R: 0.3}
    L: {depressor_labii_L: 0.4, levator_labii_L: 0.3}
  AU26:
    name: jaw drop
    muscles: {jaw: 0.6, lips_part: 0.6}
  AU27:
    name: mouth stretch
    muscles: {jaw: 1.0, lips_part: 1.0}
    R: {risorius_R: 0.2}
    L: {risorius_L: 0.2}
  AU41:
    name: lid droop
    R: {lid_upper_R: 0.3}
    L: {lid_upper_L: 0.3}
  AU42:
    name: slit
    R: {lid_upper_R: 0.55, lid_lower_R: 0.3}
    L: {lid_upper_L: 0.55, lid_lower_L: 0.3}
  AU43:
    name: eyes closed
    R: {lid_upper_R: 1.0, lid_lower_R: 0.15}
    L: {lid_upper_L: 1.0, lid_lower_L: 0.15}
  AU44:
    name: squint
    R: {lid_lower_R: 0.6, lid_upper_R: 0.3, orbicularis_oculi_R: 0.3}
    L: {lid_lower_L: 0.6, lid_upper_L: 0.3, orbicularis_oculi_L: 0.3}
  AU45:
    name: blink
    R: {lid_upper_R: 1.0, lid_lower_R: 0.15}
    L: {lid_upper_L: 1.0, lid_lower_L: 0.15}
  AU61:
    name: eyes turn left
    muscles: {gaze_yaw_R: 1.0, gaze_yaw_L: 1.0}
  AU62:
    name: eyes turn right
    muscles: {gaze_yaw_R: -1.0, gaze_yaw_L: -1.0}
  AU63:
    name: eyes up
    muscles: {gaze_pitch_R: 1.0, gaze_pitch_L: 1.0}
  AU64:
    name: eyes down
    muscles: {gaze_pitch_R: -1.0, gaze_pitch_L: -1.0}

# Presets: thesis table 1.2 for the first five, tuned against its chapter 1.2.1 descriptions, disgust and contempt
# from the same chapter (asymmetric raised upper lip; one-sided smile); re-tuned side by side with ICT-FaceKit's
# artist ARKit shapes driven by the same recipe (python -m benchmarks.arkit_sheet) and on the default, MakeHuman and
# auto-rigged heads. Muscles clamp at 1, so AU4 1.4 raises only the procerus past AU4 1.0. Our AU25/AU26 dropped the
# lip corners more than ARKit's jawOpen does (lips_part's soft corners now hold them, docs/fidelity.md): surprise
# narrows the open mouth with a little AU18, and joy parts the lips with AU25 and AU10 (no AU26), which kept the
# lower lip from sagging into a grimace. Anger is EMFACS' 4+5+7+10+23+25 (the brows down and together, the lids
# tightened, the upper lip raised off the teeth by tightened lips, with a sneer): the pressed-lip prototype
# (4+5+7+17+23+24) read as anger 0.51 on the artist's shapes and 0.05-0.17 on the default, MakeHuman-auto and Lee
# Perry-Smith heads; this one read 1.00 on the artist's and 0.35-0.95 on ours (docs/expression-reading.md).
# Sadness' brows and lids are a little heavier (AU4 0.6, AU41 0.4) and its chin raised more (AU17 0.5).
# Anger's corners are pulled down against the raised upper lip (AU15 0.8), with the full sneer (AU9 1.0): on some
# heads the raised corners read as a smile (MakeHuman's auto rig: anger 0.24, now 0.66). Surprise drops the jaw
# fully (AU26 1.0, as ICT's jawOpen at 1) and fear half way (AU26 0.5): both read more often on every head.
expressions:
  surprise: {AU1: 1.0, AU2: 1.0, AU5: 1.0, AU26: 1.0, AU25: 0.3, AU18: 0.5}
  fear: {AU1: 1.0, AU2: 0.5, AU4: 0.3, AU5: 1.0, AU20: 1.0, AU25: 0.6, AU26: 0.5, AU15: 0.2}
  anger: {AU4: 1.4, AU7: 1.0, AU5: 0.3, AU9: 1.0, AU10: 0.8, AU23: 0.6, AU25: 0.4, AU16: 0.3, AU15: 0.8}
  joy: {AU6: 1.0, AU12: 1.0, AU10: 0.25, AU25: 0.3}
  sadness: {AU1: 1.0, AU4: 0.6, AU15: 1.0, AU17: 0.5, AU16: 0.2, AU20: 0.2, AU41: 0.4}
  disgust: {AU9: 0.6, AU10: 0.5, AU10R: 0.3, AU4: 0.4, AU15: 0.4, AU16: 0.5, AU25: 0.5, AU26: 0.1}
  contempt: {AU12R: 0.6, AU14R: 1.0, AU2R: 0.2}
