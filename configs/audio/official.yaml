# The official preset: the authors' music features (DESIGN §5.2) under librosa 0.8.1 defaults -
# hop 736 (59.92 frames/s), reflect padding, amplitude_to_db of the power mel, their clip rule.
# Same values as audio::official_preset().
# preset name, recorded with the features
name: official
# Hz; songs at other rates are resampled to it (libsoxr)
sample_rate: 44100.0
# motion frames per second of the dances
fps: 60.0
stft:
  # FFT and window length in samples (periodic Hann)
  n_fft: 1024
  # samples between frames; 0 = sample_rate / fps
  hop: 736
  # centred frames padded with (zero|reflect)
  padding: reflect
mel:
  # mel bands
  n_mels: 80
  # lowest band edge in Hz
  fmin: 0.0
  # highest band edge in Hz; 0 = sample_rate / 2
  fmax: 0.0
  # mel scale (slaney|htk)
  scale: slaney
  # band normalisation (slaney|none)
  norm: slaney
db:
  # power: power_to_db; amplitude: amplitude_to_db of the power mel (the authors') (power|amplitude)
  scale: amplitude
  # reference value (0 dB)
  ref: 1.0
  # smallest value before the log
  amin: 1.0000000000000001e-05
  # floor this many dB below the maximum; < 0 = none
  top_db: 80.0
clip:
  # features of a dance of F frames: frames = STFT frames 0..F-1; authors = cut and repeat tail (frames|authors)
  rule: authors
  # (x - mean) / (max - min) over the clip
  normalize: true
onset:
  # frames between compared spectra
  lag: 1
  # n_fft of onset_strength's centring shift (librosa: 2048)
  n_fft: 2048
  # across bands (mean|median)
  aggregate: mean
beats:
  # centre of the tempo prior
  start_bpm: 120.0
  # how strictly beats keep the tempo
  tightness: 100.0
  # drop weak leading and trailing beats
  trim: true
