#!/usr/bin/env python3
"""Joins songs into one MP3 of at least SECONDS, stereo at 320 kb/s CBR like the AIST++ songs,
through the system's libsndfile (1.1+ writes MP3 with LAME) by ctypes: bench/view_page.sh needs an
80-second song and the shared data's longest is 54 s. Usage: view_long_song.py OUT SECONDS IN..."""
import ctypes
import ctypes.util
import sys

SFM_READ, SFM_WRITE = 0x10, 0x20
SF_FORMAT_MPEG, SF_FORMAT_MPEG_LAYER_III = 0x230000, 0x0082
SFC_SET_COMPRESSION_LEVEL, SFC_SET_BITRATE_MODE = 0x1301, 0x1305
SF_BITRATE_MODE_CONSTANT = 0


class SfInfo(ctypes.Structure):
    _fields_ = [("frames", ctypes.c_int64), ("samplerate", ctypes.c_int), ("channels", ctypes.c_int),
                ("format", ctypes.c_int), ("sections", ctypes.c_int), ("seekable", ctypes.c_int)]


def main(out, seconds, inputs):
    sf = ctypes.CDLL(ctypes.util.find_library("sndfile"))
    sf.sf_open.restype = ctypes.c_void_p
    sf.sf_open.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.POINTER(SfInfo)]
    sf.sf_readf_float.restype = ctypes.c_int64
    sf.sf_readf_float.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_float), ctypes.c_int64]
    sf.sf_writef_float.restype = ctypes.c_int64
    sf.sf_writef_float.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_float), ctypes.c_int64]
    sf.sf_command.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_void_p, ctypes.c_int]
    sf.sf_close.argtypes = [ctypes.c_void_p]

    writer = None
    written = 0
    chunk = 65536
    for name in inputs * 100:  # as many passes over the inputs as it takes
        info = SfInfo()
        reader = sf.sf_open(name.encode(), SFM_READ, ctypes.byref(info))
        if not reader:
            sys.exit(f"error: {name}: cannot open")
        if writer is None:
            out_info = SfInfo(samplerate=info.samplerate, channels=info.channels,
                              format=SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III)
            writer = sf.sf_open(out.encode(), SFM_WRITE, ctypes.byref(out_info))
            if not writer:
                sys.exit(f"error: {out}: libsndfile cannot write MP3 here")
            mode = ctypes.c_int(SF_BITRATE_MODE_CONSTANT)
            sf.sf_command(writer, SFC_SET_BITRATE_MODE, ctypes.byref(mode), ctypes.sizeof(mode))
            level = ctypes.c_double(0.0)  # least compression: 320 kb/s
            sf.sf_command(writer, SFC_SET_COMPRESSION_LEVEL, ctypes.byref(level), ctypes.sizeof(level))
            rate, channels = info.samplerate, info.channels
        buffer = (ctypes.c_float * (chunk * channels))()
        while written < seconds * rate:
            n = sf.sf_readf_float(reader, buffer, min(chunk, int(seconds * rate) - written))
            if n <= 0:
                break
            sf.sf_writef_float(writer, buffer, n)
            written += n
        sf.sf_close(reader)
        if written >= seconds * rate:
            break
    sf.sf_close(writer)
    print(f"{out}: {written / rate:.1f} s, {channels} channels at {rate} Hz")


if __name__ == "__main__":
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    main(sys.argv[1], float(sys.argv[2]), sys.argv[3:])
