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

forehead_center: [0.0000, 4.9916, 8.3100]
glabella: [0.0000, 1.4801, 9.4336]
nasion: [0.0000, 0.5813, 9.4109]
brow_R_inner: [-1.5837, 1.7170, 9.3983]
brow_L_inner: [1.5837, 1.7170, 9.3983]
brow_R_mid: [-3.0885, 1.9807, 9.3047]
brow_L_mid: [3.0885, 1.9807, 9.3047]
brow_R_outer: [-4.9660, 1.6924, 8.1145]
brow_L_outer: [4.9660, 1.6924, 8.1145]
frontalis_R: [-2.7533, 4.3562, 7.8035]
frontalis_L: [2.7533, 4.3562, 7.8035]
corrugator_R: [-1.2396, 1.3759, 9.4168]
corrugator_L: [1.2396, 1.3759, 9.4168]
procerus: [0.0000, -0.0034, 9.4770]
eye_R_center: [-3.1500, 0.0000, 7.2500]
eye_L_center: [3.1500, 0.0000, 7.2500]
lid_R_upper: [-3.1282, 0.5889, 8.5519]
lid_L_upper: [3.1282, 0.5889, 8.5519]
lid_R_lower: [-3.1271, -0.4834, 8.5938]
lid_L_lower: [3.1271, -0.4834, 8.5938]
eye_R_inner_corner: [-1.8114, -0.0523, 7.9438]
eye_L_inner_corner: [1.8114, -0.0523, 7.9438]
eye_R_outer_corner: [-4.4180, 0.0825, 7.9015]
eye_L_outer_corner: [4.4180, 0.0825, 7.9015]
orbicularis_oculi_R: [-4.8112, -0.1921, 6.9737]
orbicularis_oculi_L: [4.8112, -0.1921, 6.9737]
nose_bridge: [0.0000, -1.8374, 10.4017]
nose_tip: [0.0000, -4.0085, 11.5780]
nostril_R: [-0.5984, -5.1384, 9.5370]
nostril_L: [0.5984, -5.1384, 9.5370]
nasalis_R: [-0.7867, -2.5180, 8.7549]
nasalis_L: [0.7867, -2.5180, 8.7549]
subnasale: [0.0000, -5.5087, 9.1710]
levator_labii_R: [-1.8564, -1.9760, 8.5440]
levator_labii_L: [1.8564, -1.9760, 8.5440]
zygomatic_minor_R: [-3.5182, -2.2505, 7.9436]
zygomatic_minor_L: [3.5182, -2.2505, 7.9436]
zygomatic_origin_R: [-5.2401, -2.2264, 7.2824]
zygomatic_origin_L: [5.2401, -2.2264, 7.2824]
cheekbone_R: [-4.4712, -1.7056, 7.7230]
cheekbone_L: [4.4712, -1.7056, 7.7230]
cheek_R: [-3.7641, -4.9505, 7.8647]
cheek_L: [3.7641, -4.9505, 7.8647]
temple_R: [-6.0291, 1.8495, 4.2850]
temple_L: [6.0291, 1.8495, 4.2850]
upper_lip_center: [0.0000, -6.9985, 9.5297]
lower_lip_center: [0.0000, -7.9388, 9.4096]
mouth_center: [-0.0000, -6.7396, 8.3243]
lip_corner_R: [-2.3889, -6.9614, 7.7557]
lip_corner_L: [2.3889, -6.9614, 7.7557]
risorius_R: [-5.0232, -7.2034, 5.7790]
risorius_L: [5.0232, -7.2034, 5.7790]
buccinator_R: [-3.6064, -7.2187, 7.2279]
buccinator_L: [3.6064, -7.2187, 7.2279]
depressor_anguli_R: [-2.1021, -10.3813, 8.4339]
depressor_anguli_L: [2.1021, -10.3813, 8.4339]
depressor_labii_R: [-1.0584, -8.6973, 8.4378]
depressor_labii_L: [1.0584, -8.6973, 8.4378]
mentalis_R: [-0.6834, -9.6035, 8.7751]
mentalis_L: [0.6834, -9.6035, 8.7751]
masseter_R: [-6.0219, -5.8796, 2.7847]
masseter_L: [6.0219, -5.8796, 2.7847]
chin: [0.0000, -10.4349, 8.7361]
jaw_pivot_R: [-5.1750, -1.3000, 0.4000]
jaw_pivot_L: [5.1750, -1.3000, 0.4000]
jaw_angle_R: [-5.9968, -8.7592, 0.3417]
jaw_angle_L: [5.9968, -8.7592, 0.3417]
ear_R: [-7.9499, -0.9421, -1.0579]
ear_L: [7.9499, -0.9421, -1.0579]
neck_base: [-0.0000, -20.2000, -1.5549]
eye_radius: 1.2000
