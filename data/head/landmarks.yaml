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
glabella: [0.0000, 1.4862, 9.4541]
nasion: [0.0000, 0.5993, 9.4969]
brow_R_inner: [-1.5836, 1.7168, 9.3978]
brow_L_inner: [1.5836, 1.7168, 9.3978]
brow_R_mid: [-3.0872, 1.9793, 9.3007]
brow_L_mid: [3.0872, 1.9793, 9.3007]
brow_R_outer: [-4.9659, 1.6923, 8.1143]
brow_L_outer: [4.9659, 1.6923, 8.1143]
frontalis_R: [-2.7533, 4.3562, 7.8035]
frontalis_L: [2.7533, 4.3562, 7.8035]
corrugator_R: [-1.2396, 1.3759, 9.4170]
corrugator_L: [1.2396, 1.3759, 9.4170]
procerus: [0.0000, 0.0059, 9.5394]
eye_R_center: [-3.1500, 0.0000, 7.2500]
eye_L_center: [3.1500, 0.0000, 7.2500]
lid_R_upper: [-3.1282, 0.5889, 8.5519]
lid_L_upper: [3.1282, 0.5889, 8.5519]
lid_R_lower: [-3.1271, -0.4834, 8.5938]
lid_L_lower: [3.1271, -0.4834, 8.5938]
eye_R_inner_corner: [-1.8267, -0.0401, 8.0154]
eye_L_inner_corner: [1.8267, -0.0401, 8.0154]
eye_R_outer_corner: [-4.4180, 0.0825, 7.9015]
eye_L_outer_corner: [4.4180, 0.0825, 7.9015]
orbicularis_oculi_R: [-4.8830, -0.1726, 7.0852]
orbicularis_oculi_L: [4.8830, -0.1726, 7.0852]
nose_bridge: [0.0000, -1.8352, 10.3297]
nose_tip: [0.0000, -4.0023, 11.5481]
nostril_R: [-0.5949, -5.1172, 9.4786]
nostril_L: [0.5949, -5.1172, 9.4786]
nasalis_R: [-0.8180, -2.5586, 9.1240]
nasalis_L: [0.8180, -2.5586, 9.1240]
subnasale: [0.0000, -5.4516, 9.0333]
levator_labii_R: [-1.8734, -1.9804, 8.6267]
levator_labii_L: [1.8734, -1.9804, 8.6267]
zygomatic_minor_R: [-3.6234, -2.2730, 8.1962]
zygomatic_minor_L: [3.6234, -2.2730, 8.1962]
zygomatic_origin_R: [-5.3882, -2.2469, 7.5023]
zygomatic_origin_L: [5.3882, -2.2469, 7.5023]
cheekbone_R: [-4.5587, -1.7096, 7.8839]
cheekbone_L: [4.5587, -1.7096, 7.8839]
cheek_R: [-3.8507, -5.0298, 8.0571]
cheek_L: [3.8507, -5.0298, 8.0571]
temple_R: [-6.0373, 1.8540, 4.2915]
temple_L: [6.0373, 1.8540, 4.2915]
upper_lip_center: [0.0000, -6.9508, 9.4427]
lower_lip_center: [0.0000, -7.9100, 9.3654]
mouth_center: [-0.0000, -6.7272, 8.3030]
lip_corner_R: [-2.3773, -6.9349, 7.7156]
lip_corner_L: [2.3773, -6.9349, 7.7156]
risorius_R: [-5.1221, -7.3157, 5.9026]
risorius_L: [5.1221, -7.3157, 5.9026]
buccinator_R: [-3.6689, -7.3179, 7.3620]
buccinator_L: [3.6689, -7.3179, 7.3620]
depressor_anguli_R: [-2.0971, -10.3604, 8.4128]
depressor_anguli_L: [2.0971, -10.3604, 8.4128]
depressor_labii_R: [-1.0532, -8.6614, 8.3933]
depressor_labii_L: [1.0532, -8.6614, 8.3933]
mentalis_R: [-0.6809, -9.5737, 8.7410]
mentalis_L: [0.6809, -9.5737, 8.7410]
masseter_R: [-6.2895, -6.0742, 2.9306]
masseter_L: [6.2895, -6.0742, 2.9306]
chin: [0.0000, -10.4187, 8.7193]
jaw_pivot_R: [-5.1750, -1.3000, 0.4000]
jaw_pivot_L: [5.1750, -1.3000, 0.4000]
jaw_angle_R: [-6.0857, -8.8669, 0.3541]
jaw_angle_L: [6.0857, -8.8669, 0.3541]
ear_R: [-7.6003, -0.9666, -1.0334]
ear_L: [7.6003, -0.9666, -1.0334]
neck_base: [0.0000, -19.2000, -1.5238]
eye_radius: 1.2000
