#!/usr/bin/env python3
"""Writes the seed corpora of tests/fuzz/corpus/ that are not copies of the project's own files.

Each seed is a small valid input of its reader (plus a few near misses), written from the
formats' documented layouts: PCD v0.7 (ascii, binary, binary_compressed with LZF literal runs),
16-bit greyscale PNG and TIFF, the CSV files of docs/simulator.md, OpenCV and ROS camera YAML,
ViSP camera XML, RTDE packages and Modbus TCP requests. The cell, scenario and camera seeds that
are copies of config/cells and datasets/scenarios are copied by this script too. Run it from the
repository root: python3 tests/fuzz/make_seeds.py
"""
import os
import shutil
import struct
import zlib

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")
W, H = 4, 3  # the frame harnesses' camera (fuzz_frame_common.hpp)


def put(harness, name, data):
    d = os.path.join(ROOT, harness)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


def depths():
    return [0.5 + 0.01 * i for i in range(W * H)]


def pcd_header(fields, sizes, types, counts, data):
    return ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
            f"FIELDS {' '.join(fields)}\nSIZE {' '.join(map(str, sizes))}\n"
            f"TYPE {' '.join(types)}\nCOUNT {' '.join(map(str, counts))}\n"
            f"WIDTH {W}\nHEIGHT {H}\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {W * H}\nDATA {data}\n")


def lzf_literal(raw):
    out = bytearray()
    for i in range(0, len(raw), 32):
        chunk = raw[i:i + 32]
        out.append(len(chunk) - 1)
        out += chunk
    return bytes(out)


def pcd_seeds():
    z = depths()
    pts = [(0.1 * (i % W), 0.1 * (i // W), zz) for i, zz in enumerate(z)]
    xyz = (["x", "y", "z"], [4, 4, 4], ["F", "F", "F"], [1, 1, 1])
    ascii_rows = "".join(f"{x:.3f} {y:.3f} {zz:.3f}\n" for x, y, zz in pts)
    ascii_rows = ascii_rows.replace("0.610", "nan", 1)
    put("pcd", "ascii.pcd", pcd_header(*xyz, "ascii") + ascii_rows)
    binary = b"".join(struct.pack("<fff", *p) for p in pts)
    put("pcd", "binary.pcd", pcd_header(*xyz, "binary").encode() + binary)
    # binary_compressed: the fields one after the other (all x, all y, all z), LZF-compressed.
    soa = b"".join(struct.pack(f"<{W * H}f", *[p[k] for p in pts]) for k in range(3))
    comp = lzf_literal(soa)
    put("pcd", "binary_compressed.pcd",
        pcd_header(*xyz, "binary_compressed").encode() + struct.pack("<II", len(comp), len(soa)) +
        comp)
    # An XYZRGB cloud (rgb packed in a float), as cameras' drivers write it.
    rgb = (["x", "y", "z", "rgb"], [4, 4, 4, 4], ["F", "F", "F", "U"], [1, 1, 1, 1])
    put("pcd", "xyzrgb_binary.pcd", pcd_header(*rgb, "binary").encode() +
        b"".join(struct.pack("<fffI", *p, 0x808080) for p in pts))
    put("pcd", "not_organized.pcd",
        pcd_header(*xyz, "ascii").replace(f"WIDTH {W}\nHEIGHT {H}", f"WIDTH {W * H}\nHEIGHT 1") +
        ascii_rows)


def png16(w, h, rows):
    raw = b"".join(b"\x00" + b"".join(struct.pack(">H", v) for v in r) for r in rows)

    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 16, 0, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def tiff16(w, h, values):
    pixels = struct.pack(f"<{w * h}H", *values)
    entries = [(256, 3, 1, w), (257, 3, 1, h), (258, 3, 1, 16), (259, 3, 1, 1), (262, 3, 1, 1),
               (273, 4, 1, 8), (277, 3, 1, 1), (278, 3, 1, h), (279, 4, 1, len(pixels))]
    ifd_at = 8 + len(pixels)
    out = b"II*\x00" + struct.pack("<I", ifd_at) + pixels + struct.pack("<H", len(entries))
    for tag, typ, count, value in entries:
        v = struct.pack("<HH", value, 0) if typ == 3 else struct.pack("<I", value)
        out += struct.pack("<HHI", tag, typ, count) + v
    return out + struct.pack("<I", 0)


def image_seeds():
    mm = [int(z * 1000) for z in depths()]
    rows = [mm[r * W:(r + 1) * W] for r in range(H)]
    put("depth_png", "depth.png", png16(W, H, rows))
    put("depth_png", "wrong_size.png", png16(2, 2, [[1000, 0], [65535, 1]]))
    put("depth_tiff", "depth.tif", tiff16(W, H, mm))
    put("depth_tiff", "wrong_size.tif", tiff16(2, 2, [1000, 0, 65535, 1]))


def csv_seeds():
    put("frames_csv", "frames.csv", "index,timestamp\n0,0.000000\n1,0.033333\n2,0.066667\n")
    put("frames_csv", "issues.csv", "index,timestamp\r\n0,0.0\r\n0,0.1\r\nx,1\r\n\r\n5,9.5\r\n")
    put("joints_csv", "joints.csv",
        "timestamp,q1,q2,q3,q4,q5,q6,gripper,carried_object\n"
        "0.000000,0.0,-1.570796,1.570796,-1.570796,-1.570796,0.0,0.0,\n"
        "0.008000,0.001,-1.570796,1.570796,-1.570796,-1.570796,0.0,0.85,motor_frame\n")
    put("joints_csv", "bad_rows.csv",
        "timestamp,q1,q2,q3,q4,q5,q6,gripper\n0.1,1,2,3,4,5,6,0,\n0.1,1,2,3,4,5,6,0,\n"
        "inf,1,2,3,4,5,6,0,\n0.2,1,2,3\n")
    put("truth_csv", "truth.csv",
        "frame,timestamp,person_present,person_in_danger,danger_overlap_cells,a,b,c,d,e,fault\n"
        "0,0.000000,0,0,0,0,0,0,0,0,\n1,0.033333,1,1,12,0,0,0,0,0,camera_dropout\n")
    put("live_inputs_csv", "live_inputs.csv",
        "after_frame,time,kind,source\n-1,0.010,tick,\n0,0.040,stop,plc\n0,0.050,fault,"
        "camera lost\n3,0.120,resume,operator\n4,0.130,confirm,button\n")


def text_seeds():
    put("dataset_yaml", "dataset.yaml",
        "name: intrusions\ncameras:\n  - {name: ceiling, width: 512, height: 424, rate_hz: 30,"
        " depth_dir: depth, cloud_dir: clouds}\nframe_count: 300\ncell: cell.yaml\n"
        "scenario: intrusions.yaml\nseed: 3\nduration: 10\nmode: closed_loop\nsynthetic: true\n"
        "detection_capability: 0.01\nversion: 0.1.0\n")
    put("camera_file", "ros_camera_info.yaml",
        "image_width: 512\nimage_height: 424\ncamera_name: ir\ncamera_matrix:\n  rows: 3\n"
        "  cols: 3\n  data: [366.9, 0, 243.0, 0, 364.8, 207.7, 0, 0, 1]\n"
        "distortion_model: plumb_bob\ndistortion_coefficients:\n  rows: 1\n  cols: 5\n"
        "  data: [0.0966, -0.271, 0, 0, 0.105]\nrectification_matrix:\n  rows: 3\n  cols: 3\n"
        "  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\nprojection_matrix:\n  rows: 3\n  cols: 4\n"
        "  data: [366.9, 0, 243.0, 0, 0, 364.8, 207.7, 0, 0, 0, 1, 0]\n")
    put("camera_file", "opencv_no_size.yaml",
        "%YAML:1.0\n---\ncameraMatrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
        "   data: [ 366.95, 0., 242.99, 0., 364.79, 207.70, 0., 0., 1. ]\n"
        "distortionCoefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
        "   data: [ 9.6e-02, -2.7e-01, 0., 0., 1.05e-01 ]\n")
    put("extrinsics", "t_robot_camera.yaml",
        "%YAML:1.0\n---\nT_robot_camera: !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n"
        "   data: [ 1., 0., 0., 0.1, 0., -1., 0., 0.4, 0., 0., -1., 2.5, 0., 0., 0., 1. ]\n"
        "method: \"eye_to_hand park + refinement\"\nviews: 14\nrms_reprojection_px: 0.31\n"
        "max_residual_mm: 1.2\nmax_residual_deg: 0.15\n")
    put("visp_xml", "camera.xml",
        '<?xml version="1.0"?>\n<root>\n  <!--This file stores intrinsic camera parameters-->\n'
        "  <camera>\n    <name>Camera</name>\n    <image_width>640</image_width>\n"
        "    <image_height>480</image_height>\n    <model>\n"
        "      <type>perspectiveProjWithoutDistortion</type>\n      <px>605.1</px>\n"
        "      <py>604.9</py>\n      <u0>325.9</u0>\n      <v0>244.4</v0>\n    </model>\n"
        "    <model>\n      <type>perspectiveProjWithDistortion</type>\n      <px>603.2</px>\n"
        "      <py>603.0</py>\n      <u0>326.4</u0>\n      <v0>244.7</v0>\n"
        "      <kud>-0.0152</kud>\n      <kdu>0.0153</kdu>\n    </model>\n  </camera>\n</root>\n")


def rtde_pkg(t, payload):
    return struct.pack(">HB", len(payload) + 3, ord(t)) + payload


def rtde_seeds():
    v2 = (b"\x01" + rtde_pkg("V", b"\x01") + rtde_pkg("v", struct.pack(">IIII", 5, 11, 0, 108)) +
          rtde_pkg("O", b"\x01" + b"DOUBLE,VECTOR6D,INT32") + rtde_pkg("I", b"\x02UINT32,INT32") +
          rtde_pkg("S", b"\x01") +
          rtde_pkg("U", b"\x01" + struct.pack(">d6di", 12.5, *([0.1] * 6), 7)) +
          rtde_pkg("M", b"\x05hello\x04fake\x03") + rtde_pkg("P", b"\x01"))
    put("rtde", "session_v2.bin", v2)
    v1 = (b"\x0a" + rtde_pkg("V", b"\x00\x01") + rtde_pkg("O", b"DOUBLE,NOT_FOUND") +
          rtde_pkg("U", struct.pack(">d6di", 1.0, *([0.0] * 6), 3)) + rtde_pkg("M", b"\x03hi"))
    put("rtde", "session_v1.bin", v1)
    put("rtde", "bad_size.bin", b"\x00\x00\x02U")


def modbus_adu(tid, unit, pdu):
    return struct.pack(">HHHB", tid, 0, len(pdu) + 1, unit) + pdu


def modbus_seeds():
    reqs = (modbus_adu(1, 1, b"\x01\x00\x00\x00\x01") + modbus_adu(2, 1, b"\x02\x00\x00\x00\x01") +
            modbus_adu(3, 1, b"\x04\x00\x00\x00\x07") + modbus_adu(4, 1, b"\x03\x00\x00\x00\x02") +
            modbus_adu(5, 1, b"\x06\x00\x01\x00\x2a") +
            modbus_adu(6, 1, b"\x10\x00\x00\x00\x02\x04\x00\x01\x00\x2b"))
    put("modbus", "poll.bin", reqs)
    put("modbus", "refused.bin", modbus_adu(7, 1, b"\x05\x00\x00\xff\x00") +
        modbus_adu(8, 1, b"\x0f\x00\x00\x00\x01\x01\x01") + modbus_adu(9, 1, b"\x2b\x0e\x01\x00"))
    put("modbus", "other.bin", modbus_adu(10, 1, b"\x16\x00\x00\xff\xff\x00\x01") +
        modbus_adu(11, 1, b"\x17\x00\x00\x00\x02\x00\x01\x00\x01\x02\x00\x05") +
        modbus_adu(12, 1, b"\x11") + modbus_adu(13, 1, b"\x03\x00\x05\x00\x01"))


def copies():
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    for harness, rel in [("cell_yaml", "config/cells/tabletop_kinect.yaml"),
                         ("scenario_yaml", "datasets/scenarios/empty_cell.yaml"),
                         ("scenario_yaml", "datasets/scenarios/faults.yaml"),
                         ("scenario_yaml", "datasets/scenarios/buttons.yaml"),
                         ("camera_file", "config/cells/engine_assembly_projector.yaml"),
                         ("extrinsics", "config/cells/engine_assembly_projector_pose.yaml")]:
        d = os.path.join(ROOT, harness)
        os.makedirs(d, exist_ok=True)
        shutil.copy(os.path.join(repo, rel), os.path.join(d, os.path.basename(rel)))


if __name__ == "__main__":
    pcd_seeds()
    image_seeds()
    csv_seeds()
    text_seeds()
    rtde_seeds()
    modbus_seeds()
    copies()
