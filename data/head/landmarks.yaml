# Landmarks of mimika's generated default head (rest pose), written by `mimika head`.
# Coordinates in cm: +Y up, +Z front (the face looks toward +Z), +X the head's LEFT.
# R = the person's right (-X), L = the person's left (+X). Points lie on the skin unless noted.
#
#   forehead_center          middle of the forehead, on the skin
#   glabella                 between the brows, above the nose
#   nasion                   deepest point of the nose bridge between the eyes
#   brow_{S}_inner           inner end of the brow hair (corrugator pulls it)
#   brow_{S}_mid             middle of the brow arch
#   brow_{S}_outer           outer end of the brow hair
#   frontalis_{S}            frontalis muscle: upper forehead point above the brow middle
#   corrugator_{S}           corrugator origin: bone just above the nose end of the brow
#   procerus                 procerus origin on the nose bridge
#   eye_{S}_center           eyeball centre (inner point; lid rotations pivot here)
#   lid_{S}_upper            middle of the upper lid margin
#   lid_{S}_lower            middle of the lower lid margin
#   eye_{S}_inner            inner eye corner (medial canthus)
#   eye_{S}_outer            outer eye corner (lateral canthus)
#   orbicularis_oculi_{S}    skin at the outer orbital rim (crow's feet)
#   nose_bridge              the nose's back (dorsum) at the height of the eyes
#   nose_tip                 nose tip (pronasale)
#   nostril_{S}              nostril opening, under the nose
#   nasalis_{S}              side of the nose (nasalis)
#   subnasale                where the columella meets the upper lip
#   levator_labii_{S}        levator labii superioris origin below the eye
#   zygomatic_minor_{S}      zygomaticus minor origin on the cheekbone
#   zygomatic_origin_{S}     zygomaticus major origin on the cheekbone
#   cheekbone_{S}            most prominent point of the cheekbone
#   cheek_{S}                soft cheek below the cheekbone
#   temple_{S}               temple, behind the outer brow
#   upper_lip_center         middle of the upper lip's red part
#   lower_lip_center         middle of the lower lip's red part
#   mouth_center             between the lips at the mouth opening (inner point)
#   lip_corner_{S}           mouth corner (commissure)
#   risorius_{S}             risorius origin on the cheek toward the ear
#   buccinator_{S}           buccinator: cheek skin beside the molars
#   depressor_anguli_{S}     depressor anguli oris origin on the jaw below the mouth corner
#   depressor_labii_{S}      depressor labii inferioris origin below the lower lip
#   mentalis_{S}             mentalis origin on the chin
#   masseter_{S}             masseter belly on the jaw side
#   chin                     chin point (pogonion)
#   jaw_pivot_{S}            the jaw's turning axis at each side, below the joint in front of the ear (inner point)
#   jaw_hinge                middle of the jaw's turning axis, where artist jaw-open shapes rotate (inner point)
#   jaw_angle_{S}            jaw angle (gonion), on the skin
#   ear_{S}                  outermost point of the ear (on the ear part)
#   neck_base                centre of the neck cut (inner point)
#   eye_radius               eyeball radius (a number, not a point)

forehead_center: [0.0000, 5.8870, 8.7338]
glabella: [0.0000, 1.6069, 9.8563]
nasion: [0.0000, 0.6541, 9.7579]
brow_R_inner: [-1.2750, 1.9679, 9.6997]
brow_L_inner: [1.2750, 1.9679, 9.6997]
brow_R_mid: [-3.1704, 2.0667, 9.4075]
brow_L_mid: [3.1704, 2.0667, 9.4075]
brow_R_outer: [-5.1889, 1.2093, 7.3063]
brow_L_outer: [5.1889, 1.2093, 7.3063]
frontalis_R: [-3.0014, 4.8840, 8.5519]
frontalis_L: [3.0014, 4.8840, 8.5519]
corrugator_R: [-1.2803, 1.4702, 9.7422]
corrugator_L: [1.2803, 1.4702, 9.7422]
procerus: [0.0000, 0.0292, 9.6947]
eye_R_center: [-3.1500, 0.0000, 7.2500]
eye_L_center: [3.1500, 0.0000, 7.2500]
lid_R_upper: [-3.1443, 0.4957, 8.6355]
lid_L_upper: [3.1443, 0.4957, 8.6355]
lid_R_lower: [-3.1344, -0.4433, 8.6255]
lid_L_lower: [3.1344, -0.4433, 8.6255]
eye_R_inner: [-1.8684, -0.0068, 8.2097]
eye_L_inner: [1.8684, -0.0068, 8.2097]
eye_R_outer: [-4.4471, 0.0929, 7.9569]
eye_L_outer: [4.4471, 0.0929, 7.9569]
orbicularis_oculi_R: [-5.0508, -0.1270, 7.3460]
orbicularis_oculi_L: [5.0508, -0.1270, 7.3460]
nose_bridge: [0.0000, 0.1016, 9.6923]
nose_tip: [0.0000, -3.6027, 11.7963]
nostril_R: [-1.3223, -5.0367, 10.3095]
nostril_L: [1.3223, -5.0367, 10.3095]
nasalis_R: [-0.8712, -2.6274, 9.7490]
nasalis_L: [0.8712, -2.6274, 9.7490]
subnasale: [0.0000, -4.9761, 10.4825]
levator_labii_R: [-1.9517, -2.0004, 9.0081]
levator_labii_L: [1.9517, -2.0004, 9.0081]
zygomatic_minor_R: [-3.7756, -2.3055, 8.5614]
zygomatic_minor_L: [3.7756, -2.3055, 8.5614]
zygomatic_origin_R: [-5.3828, -3.4653, 7.6888]
zygomatic_origin_L: [5.3828, -3.4653, 7.6888]
cheekbone_R: [-4.3704, -2.4357, 8.3068]
cheekbone_L: [4.3704, -2.4357, 8.3068]
cheek_R: [-4.0239, -5.1885, 8.4419]
cheek_L: [4.0239, -5.1885, 8.4419]
temple_R: [-6.6564, 2.0108, 4.5154]
temple_L: [6.6564, 2.0108, 4.5154]
upper_lip_center: [0.0000, -6.7867, 10.6953]
lower_lip_center: [0.0000, -7.6878, 10.4554]
mouth_center: [-0.0000, -6.4931, 9.2188]
lip_corner_R: [-2.3916, -6.8430, 9.2218]
lip_corner_L: [2.3916, -6.8430, 9.2218]
risorius_R: [-5.4216, -7.3169, 6.2770]
risorius_L: [5.4216, -7.3169, 6.2770]
buccinator_R: [-3.9048, -7.3572, 7.8675]
buccinator_L: [3.9048, -7.3572, 7.8675]
depressor_anguli_R: [-2.2568, -10.6964, 9.0913]
depressor_anguli_L: [2.2568, -10.6964, 9.0913]
depressor_labii_R: [-1.2200, -9.4704, 9.8018]
depressor_labii_L: [1.2200, -9.4704, 9.8018]
mentalis_R: [-0.7519, -10.7375, 9.7042]
mentalis_L: [0.7519, -10.7375, 9.7042]
masseter_R: [-6.4116, -6.1630, 2.9972]
masseter_L: [6.4116, -6.1630, 2.9972]
chin: [0.0000, -11.3787, 9.3283]
jaw_pivot_R: [-5.3000, -4.4000, 0.6000]
jaw_pivot_L: [5.3000, -4.4000, 0.6000]
jaw_hinge: [0.0000, -4.4000, 0.6000]
jaw_angle_R: [-6.1161, -8.9038, 0.8949]
jaw_angle_L: [6.1161, -8.9038, 0.8949]
ear_R: [-8.7798, -1.7655, -2.0781]
ear_L: [8.7798, -1.7655, -2.0781]
neck_base: [0.0000, -18.6000, -1.5551]
eye_radius: 1.2000
