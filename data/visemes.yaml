# Visemes for mimika's speech (docs/speech.md): the 15 of Meta's OVRLipSync set, each in FACS action units of
# data/facs.yaml on two channels, JALI's two axes (Edwards et al. 2016): 'jaw' opens the mouth, 'lips' shapes it
# (press, round, stretch). engine.face.speech blends neighbouring visemes per channel with Cohen & Massaro's
# dominance functions; a 'closure' viseme is reached exactly at the middle of its phoneme. Tuned on the default
# head (data/default.yaml) and checked on the rigged real heads (python -m benchmarks.speech).
# Adding a viseme or a phoneme is a YAML edit only.

channels:
  jaw: {anticipation: 0.05, carryover: 0.06, scale: 1.0}    # the jaw is heavy: short reach either side
  lips: {anticipation: 0.07, carryover: 0.06, scale: 1.0}

visemes:
  sil: {name: mouth at rest}
  PP:
    name: p b m, lips pressed together
    jaw: {AU26: 0.0}
    lips: {AU24: 0.6, AU23: 0.2}
    dominance: 4.0
    closure: true
  FF:
    name: f v, lower lip against the upper teeth
    jaw: {AU26: 0.14}
    lips: {AU10: 0.9, AU17: 0.3, AU25: 0.5}
    dominance: 2.0
  TH:
    name: th, tongue between the teeth
    jaw: {AU26: 0.2}
    lips: {AU25: 0.45}
  DD:
    name: t d, tongue on the ridge
    jaw: {AU26: 0.18}
    lips: {AU25: 0.4}
    dominance: 0.7
  kk:
    name: k g, back of the tongue
    jaw: {AU26: 0.3}
    lips: {AU25: 0.35}
    dominance: 0.6
  CH:
    name: ch j sh zh, lips forward
    jaw: {AU26: 0.12}
    lips: {AU22: 0.85, AU25: 0.4}
    dominance: 1.5
    anticipation: 0.12
  SS:
    name: s z, teeth close, lips spread
    jaw: {AU26: 0.18}
    lips: {AU25: 1.0, AU20: 0.45}
    dominance: 1.2
  nn:
    name: n l ng, tongue up
    jaw: {AU26: 0.22}
    lips: {AU25: 0.3}
    dominance: 0.6
  RR:
    name: r, lips slightly rounded
    jaw: {AU26: 0.14}
    lips: {AU18: 0.5, AU25: 0.3}
    anticipation: 0.1
  aa:
    name: open a
    jaw: {AU26: 1.0}
    lips: {AU25: 0.35}
    dominance: 1.2
  E:
    name: e, mid open
    jaw: {AU26: 0.6}
    lips: {AU25: 0.35, AU20: 0.2}
  ih:
    name: i, spread
    jaw: {AU26: 0.3}
    lips: {AU25: 0.35, AU20: 0.35, AU12: 0.15}
  oh:
    name: o, open round
    jaw: {AU26: 0.6}
    lips: {AU22: 0.85, AU18: 0.3, AU25: 0.2}
    dominance: 1.2
    anticipation: 0.15
  ou:
    name: u w, small round
    jaw: {AU26: 0.14}
    lips: {AU18: 0.85, AU22: 0.4, AU25: 0.6}
    dominance: 1.3
    anticipation: 0.15

# A closure takes these from a mixed-in expression (joy parts the lips with AU25 and raises the upper lip with AU10):
# the lips still meet, the smile stays.
closure_takes: [AU25, AU26, AU10, AU16]

accents:
  stress: {AU1: 0.12, AU2: 0.18}
  stress_length: 0.3
  blink: {AU45: 1.0}
  blink_length: 0.2
  blink_every: 2.5

# espeak-ng's IPA phoneme names (its phoneme events), without stress and length marks.
phonemes:
  p: PP
  b: PP
  m: PP
  f: FF
  v: FF
  θ: TH
  ð: TH
  t: DD
  d: DD
  ɾ: DD
  ʔ: DD
  k: kk
  ɡ: kk
  g: kk
  ŋ: kk
  h: kk
  x: kk
  tʃ: CH
  dʒ: CH
  ʃ: CH
  ʒ: CH
  j: ih
  s: SS
  z: SS
  n: nn
  l: nn
  ɫ: nn
  ɹ: RR
  r: RR
  ɚ: RR
  ɝ: RR
  w: ou
  ɑ: aa
  a: aa
  æ: aa
  ʌ: aa
  ɐ: aa
  aɪ: aa
  aʊ: aa
  ɑɹ: aa
  ɛ: E
  e: E
  eɪ: E
  ə: E
  ɜ: E
  ɛɹ: E
  ɪ: ih
  i: ih
  ᵻ: ih
  ɪɹ: ih
  ɔ: oh
  o: oh
  ɒ: oh
  oʊ: oh
  ɔɪ: oh
  ɔɹ: oh
  oɹ: oh
  ʊ: ou
  u: ou
  ʊɹ: ou

# ARPAbet, the phones of the CMU dictionary that PocketSphinx aligns (stress digits dropped).
arpabet:
  SIL: sil
  P: PP
  B: PP
  M: PP
  F: FF
  V: FF
  TH: TH
  DH: TH
  T: DD
  D: DD
  K: kk
  G: kk
  NG: kk
  HH: kk
  CH: CH
  JH: CH
  SH: CH
  ZH: CH
  S: SS
  Z: SS
  N: nn
  L: nn
  R: RR
  ER: RR
  Y: ih
  W: ou
  AA: aa
  AE: aa
  AH: aa
  AY: aa
  AW: aa
  EH: E
  EY: E
  IH: ih
  IY: ih
  AO: oh
  OW: oh
  OY: oh
  UH: ou
  UW: ou
