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
#   ear_{S}                  outer side of the ear
#   neck_base                centre of the neck cut (inner point)
#   eye_radius               eyeball radius (a number, not a point)

forehead_center: [0.0000, 5.5003, 9.0004]
glabella: [0.0000, 1.6077, 9.8589]
nasion: [0.0000, 0.6525, 9.7501]
brow_R_inner: [-1.6414, 1.8342, 9.7590]
brow_L_inner: [1.6414, 1.8342, 9.7590]
brow_R_mid: [-3.1567, 2.0575, 9.5212]
brow_L_mid: [3.1567, 2.0575, 9.5212]
brow_R_outer: [-5.0124, 1.7223, 8.1950]
brow_L_outer: [5.0124, 1.7223, 8.1950]
frontalis_R: [-3.0159, 4.9148, 8.5957]
frontalis_L: [3.0159, 4.9148, 8.5957]
corrugator_R: [-1.2895, 1.4916, 9.8158]
corrugator_L: [1.2895, 1.4916, 9.8158]
procerus: [0.0000, 0.0185, 9.6233]
eye_R_center: [-3.1500, 0.0000, 7.2500]
eye_L_center: [3.1500, 0.0000, 7.2500]
lid_R_upper: [-3.1491, 0.5556, 8.6303]
lid_L_upper: [3.1491, 0.5556, 8.6303]
lid_R_lower: [-3.1356, -0.4430, 8.6289]
lid_L_lower: [3.1356, -0.4430, 8.6289]
eye_R_inner_corner: [-1.8846, 0.0062, 8.2850]
eye_L_inner_corner: [1.8846, 0.0062, 8.2850]
eye_R_outer_corner: [-4.4610, 0.0979, 7.9832]
eye_L_outer_corner: [4.4610, 0.0979, 7.9832]
orbicularis_oculi_R: [-5.0985, -0.1140, 7.4200]
orbicularis_oculi_L: [5.0985, -0.1140, 7.4200]
nose_bridge: [0.0000, -1.8306, 10.1798]
nose_tip: [0.0000, -3.9601, 11.3449]
nostril_R: [-0.6209, -5.2756, 9.9155]
nostril_L: [0.6209, -5.2756, 9.9155]
nasalis_R: [-0.8522, -2.6028, 9.5258]
nasalis_L: [0.8522, -2.6028, 9.5258]
subnasale: [0.0000, -5.4000, 9.6001]
levator_labii_R: [-1.9696, -2.0050, 9.0957]
levator_labii_L: [1.9696, -2.0050, 9.0957]
zygomatic_minor_R: [-3.8241, -2.3158, 8.6778]
zygomatic_minor_L: [3.8241, -2.3158, 8.6778]
zygomatic_origin_R: [-5.5270, -2.2661, 7.7084]
zygomatic_origin_L: [5.5270, -2.2661, 7.7084]
cheekbone_R: [-4.7853, -1.7200, 8.3006]
cheekbone_L: [4.7853, -1.7200, 8.3006]
cheek_R: [-4.0052, -5.1714, 8.4004]
cheek_L: [4.0052, -5.1714, 8.4004]
temple_R: [-6.5371, 1.9478, 4.4255]
temple_L: [6.5371, 1.9478, 4.4255]
upper_lip_center: [0.0000, -7.0717, 10.2823]
lower_lip_center: [0.0000, -8.0463, 10.1889]
mouth_center: [-0.0000, -6.7625, 8.9027]
lip_corner_R: [-2.3571, -7.1629, 8.7421]
lip_corner_L: [2.3571, -7.1629, 8.7421]
risorius_R: [-4.8411, -6.9966, 5.5513]
risorius_L: [4.8411, -6.9966, 5.5513]
buccinator_R: [-3.6713, -7.3216, 7.3671]
buccinator_L: [3.6713, -7.3216, 7.3671]
depressor_anguli_R: [-2.1553, -10.6062, 8.6601]
depressor_anguli_L: [2.1553, -10.6062, 8.6601]
depressor_labii_R: [-1.1388, -9.2441, 9.1168]
depressor_labii_L: [1.1388, -9.2441, 9.1168]
mentalis_R: [-0.7254, -10.1012, 9.3448]
mentalis_L: [0.7254, -10.1012, 9.3448]
masseter_R: [-6.1863, -5.9991, 2.8743]
masseter_L: [6.1863, -5.9991, 2.8743]
chin: [0.0000, -10.4235, 9.3259]
jaw_pivot_R: [-5.3000, -1.3000, 0.9000]
jaw_pivot_L: [5.3000, -1.3000, 0.9000]
jaw_angle_R: [-6.2729, -9.0935, 0.9307]
jaw_angle_L: [6.2729, -9.0935, 0.9307]
ear_R: [-7.9728, -1.5000, -0.5893]
ear_L: [7.9728, -1.5000, -0.5893]
neck_base: [0.0000, -18.2000, -1.3878]
eye_radius: 1.2000
