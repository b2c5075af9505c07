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

forehead_center: [0.0000, 5.1299, 8.4978]
glabella: [0.0000, 1.4762, 9.4208]
nasion: [0.0000, 0.5731, 9.3717]
brow_R_inner: [-1.5819, 1.7133, 9.3871]
brow_L_inner: [1.5819, 1.7133, 9.3871]
brow_R_mid: [-3.0828, 1.9743, 9.2867]
brow_L_mid: [3.0828, 1.9743, 9.2867]
brow_R_outer: [-4.9692, 1.6945, 8.1201]
brow_L_outer: [4.9692, 1.6945, 8.1201]
frontalis_R: [-2.8047, 4.4655, 7.9586]
frontalis_L: [2.8047, 4.4655, 7.9586]
corrugator_R: [-1.2368, 1.3693, 9.3942]
corrugator_L: [1.2368, 1.3693, 9.3942]
procerus: [0.0000, -0.0209, 9.3607]
eye_R_center: [-3.1500, 0.0000, 7.2500]
eye_L_center: [3.1500, 0.0000, 7.2500]
lid_R_upper: [-3.1491, 0.5556, 8.6303]
lid_L_upper: [3.1491, 0.5556, 8.6303]
lid_R_lower: [-3.1315, -0.4443, 8.6169]
lid_L_lower: [3.1315, -0.4443, 8.6169]
eye_R_inner_corner: [-1.8675, -0.0075, 8.2055]
eye_L_inner_corner: [1.8675, -0.0075, 8.2055]
eye_R_outer_corner: [-4.4323, 0.0876, 7.9287]
eye_L_outer_corner: [4.4323, 0.0876, 7.9287]
orbicularis_oculi_R: [-4.9038, -0.1669, 7.1175]
orbicularis_oculi_L: [4.9038, -0.1669, 7.1175]
nose_bridge: [0.0000, -1.8305, 10.1761]
nose_tip: [0.0000, -3.9554, 11.3225]
nostril_R: [-0.5648, -4.9346, 8.9748]
nostril_L: [0.5648, -4.9346, 8.9748]
nasalis_R: [-0.8039, -2.5404, 8.9579]
nasalis_L: [0.8039, -2.5404, 8.9579]
subnasale: [0.0000, -5.4425, 9.0112]
levator_labii_R: [-1.8744, -1.9806, 8.6317]
levator_labii_L: [1.8744, -1.9806, 8.6317]
zygomatic_minor_R: [-3.7139, -2.2923, 8.4133]
zygomatic_minor_L: [3.7139, -2.2923, 8.4133]
zygomatic_origin_R: [-5.4215, -2.2515, 7.5517]
zygomatic_origin_L: [5.4215, -2.2515, 7.5517]
cheekbone_R: [-4.7144, -1.7168, 8.1703]
cheekbone_L: [4.7144, -1.7168, 8.1703]
cheek_R: [-3.8786, -5.0554, 8.1191]
cheek_L: [3.8786, -5.0554, 8.1191]
temple_R: [-6.0441, 1.8578, 4.2969]
temple_L: [6.0441, 1.8578, 4.2969]
upper_lip_center: [0.0000, -7.0802, 9.6787]
lower_lip_center: [0.0000, -8.0537, 9.5866]
mouth_center: [-0.0000, -6.7401, 8.3251]
lip_corner_R: [-2.4636, -7.1324, 8.0141]
lip_corner_L: [2.4636, -7.1324, 8.0141]
risorius_R: [-4.7630, -6.9080, 5.4538]
risorius_L: [4.7630, -6.9080, 5.4538]
buccinator_R: [-3.5751, -7.1690, 7.1608]
buccinator_L: [3.5751, -7.1690, 7.1608]
depressor_anguli_R: [-2.0541, -10.1786, 8.2299]
depressor_anguli_L: [2.0541, -10.1786, 8.2299]
depressor_labii_R: [-1.0533, -8.6624, 8.3945]
depressor_labii_L: [1.0533, -8.6624, 8.3945]
mentalis_R: [-0.6805, -9.5688, 8.7354]
mentalis_L: [0.6805, -9.5688, 8.7354]
masseter_R: [-5.9984, -5.8625, 2.7719]
masseter_L: [5.9984, -5.8625, 2.7719]
chin: [0.0000, -10.4253, 8.7262]
jaw_pivot_R: [-5.1750, -1.3000, 0.4000]
jaw_pivot_L: [5.1750, -1.3000, 0.4000]
jaw_angle_R: [-6.1789, -8.9797, 0.3672]
jaw_angle_L: [6.1789, -8.9797, 0.3672]
ear_R: [-7.5683, -1.5000, -1.1196]
ear_L: [7.5683, -1.5000, -1.1196]
neck_base: [-0.0000, -19.2000, -1.8681]
eye_radius: 1.2000
