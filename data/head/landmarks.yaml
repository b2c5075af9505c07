# Landmarks of mimika's generated default head (rest pose), written by `mimika head`.
# Coordinates in cm: +Y up, +Z front (the face looks toward +Z), +X the head's LEFT.
# R = the person's right (-X), L = the person's left (+X). Points lie on the skin unless noted.
#
#   forehead_center          middle of the forehead, on the skin
#   glabella                 between the brows, above the nose
#   nasion                   deepest point of the nose bridge between the eyes
#   brow_{S}_inner           inner end of the brow (corrugator pulls it)
#   brow_{S}_mid             middle of the brow arch
#   brow_{S}_outer           outer end of the brow
#   frontalis_{S}            frontalis muscle: upper forehead point above the brow middle
#   corrugator_{S}           corrugator origin: bone just above the nose end of the brow
#   procerus                 procerus origin on the nose bridge
#   eye_{S}_center           eyeball centre (inner point; lid rotations pivot here)
#   lid_{S}_upper            middle of the upper lid margin
#   lid_{S}_lower            middle of the lower lid margin
#   eye_{S}_inner_corner     inner eye corner (medial canthus)
#   eye_{S}_outer_corner     outer eye corner (lateral canthus)
#   orbicularis_oculi_{S}    skin at the outer orbital rim (crow's feet)
#   nose_bridge              middle of the nose's back (dorsum)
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
#   jaw_pivot_{S}            temporomandibular joint, in front of the ear (inner point; the jaw rotates about it)
#   jaw_angle_{S}            jaw angle (gonion), on the skin
#   ear_{S}                  outermost point of the ear (on the ear part)
#   neck_base                centre of the neck cut (inner point)
#   eye_radius               eyeball radius (a number, not a point)

forehead_center: [0.0000, 5.5003, 9.0004]
glabella: [0.0000, 1.6069, 9.8563]
nasion: [0.0000, 0.6541, 9.7579]
brow_R_inner: [-1.6282, 1.8073, 9.6762]
brow_L_inner: [1.6282, 1.8073, 9.6762]
brow_R_mid: [-3.1306, 2.0282, 9.4385]
brow_L_mid: [3.1306, 2.0282, 9.4385]
brow_R_outer: [-5.0260, 1.7310, 8.2186]
brow_L_outer: [5.0260, 1.7310, 8.2186]
frontalis_R: [-3.0159, 4.9148, 8.5957]
frontalis_L: [3.0159, 4.9148, 8.5957]
corrugator_R: [-1.2808, 1.4714, 9.7462]
corrugator_L: [1.2808, 1.4714, 9.7462]
procerus: [0.0000, 0.0292, 9.6947]
eye_R_center: [-3.1500, 0.0000, 7.2500]
eye_L_center: [3.1500, 0.0000, 7.2500]
lid_R_upper: [-3.1491, 0.5556, 8.6303]
lid_L_upper: [3.1491, 0.5556, 8.6303]
lid_R_lower: [-3.1356, -0.4429, 8.6289]
lid_L_lower: [3.1356, -0.4429, 8.6289]
eye_R_inner_corner: [-1.8684, -0.0068, 8.2097]
eye_L_inner_corner: [1.8684, -0.0068, 8.2097]
eye_R_outer_corner: [-4.4546, 0.0956, 7.9712]
eye_L_outer_corner: [4.4546, 0.0956, 7.9712]
orbicularis_oculi_R: [-5.1290, -0.1057, 7.4674]
orbicularis_oculi_L: [5.1290, -0.1057, 7.4674]
nose_bridge: [0.0000, -1.6310, 10.5059]
nose_tip: [0.0000, -3.6027, 11.7963]
nostril_R: [-0.6182, -4.8601, 10.3182]
nostril_L: [0.6182, -4.8601, 10.3182]
nasalis_R: [-0.8558, -2.6075, 9.5682]
nasalis_L: [0.8558, -2.6075, 9.5682]
subnasale: [0.0000, -4.9083, 10.0708]
levator_labii_R: [-2.0074, -2.0147, 9.2798]
levator_labii_L: [2.0074, -2.0147, 9.2798]
zygomatic_minor_R: [-3.9678, -2.3465, 9.0227]
zygomatic_minor_L: [3.9678, -2.3465, 9.0227]
zygomatic_origin_R: [-5.6854, -2.2881, 7.9436]
zygomatic_origin_L: [5.6854, -2.2881, 7.9436]
cheekbone_R: [-4.8692, -1.7239, 8.4548]
cheekbone_L: [4.8692, -1.7239, 8.4548]
cheek_R: [-4.2022, -5.3520, 8.8381]
cheek_L: [4.2022, -5.3520, 8.8381]
temple_R: [-6.5371, 1.9478, 4.4255]
temple_L: [6.5371, 1.9478, 4.4255]
upper_lip_center: [0.0000, -7.0286, 10.5572]
lower_lip_center: [0.0000, -7.9697, 10.4176]
mouth_center: [-0.0000, -6.7693, 9.2301]
lip_corner_R: [-2.3910, -7.2431, 9.2194]
lip_corner_L: [2.3910, -7.2431, 9.2194]
risorius_R: [-5.3360, -7.5586, 6.1701]
risorius_L: [5.3360, -7.5586, 6.1701]
buccinator_R: [-3.9898, -7.8267, 8.0496]
buccinator_L: [3.9898, -7.8267, 8.0496]
depressor_anguli_R: [-2.2456, -10.9875, 9.0437]
depressor_anguli_L: [2.2456, -10.9875, 9.0437]
depressor_labii_R: [-1.2022, -9.6751, 9.6520]
depressor_labii_L: [1.2022, -9.6751, 9.6520]
mentalis_R: [-0.7466, -10.3525, 9.6324]
mentalis_L: [0.7466, -10.3525, 9.6324]
masseter_R: [-6.3210, -6.0971, 2.9478]
masseter_L: [6.3210, -6.0971, 2.9478]
chin: [0.0000, -10.4343, 9.5888]
jaw_pivot_R: [-5.3000, -1.3000, 0.9000]
jaw_pivot_L: [5.3000, -1.3000, 0.9000]
jaw_angle_R: [-6.2479, -9.0633, 0.9250]
jaw_angle_L: [6.2479, -9.0633, 0.9250]
ear_R: [-8.8548, -1.0405, -2.0298]
ear_L: [8.8548, -1.0405, -2.0298]
neck_base: [0.0000, -18.2000, -1.3878]
eye_radius: 1.2000
