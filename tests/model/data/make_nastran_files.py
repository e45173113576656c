#!/usr/bin/env python3
"""Writes the NASTRAN forms (DMIG small/large field, OUTPUT4 ASCII) of the 4-DOF
reference model whose Matrix Market form is chain4_k.mtx / chain4_m.mtx.

The files are committed; this script documents their column layout and is
re-run by hand only. Every number is written as a literal string so that all
forms hold the same decimal values (they must load to identical doubles).
"""
import pathlib

HERE = pathlib.Path(__file__).parent


def small(*fields, cont=""):
    """One small-field card: 8-column fields 1..9 and continuation field 10."""
    out = ""
    for f in fields:
        assert len(f) <= 8, f
        out += f.ljust(8) if not f.startswith(">") else f[1:].rjust(8)
    out = out.ljust(72)
    return (out + cont).rstrip() + "\n"


def large(first, *fields, cont=""):
    """One large-field card: an 8-column field 1, 16-column fields 2..5."""
    out = first.ljust(8)
    for f in fields:
        assert len(f) <= 16, f
        out += f.ljust(16) if not f.startswith(">") else f[1:].rjust(16)
    out = out.ljust(72)
    return (out + cont).rstrip() + "\n"


# '>' marks a right-justified field.
pch = "$ 4-DOF reference model. KAAX: symmetric (IFO 6), upper triangle, small field;\n"
pch += "$ MAAX: square (IFO 1), free field and tabs. Rows q7, 101.x, 101.y, 102.rz.\n"
pch += small("DMIG", "KAAX", ">0", ">6", ">2", ">0", "", "", ">4")
pch += small("DMIG", "KAAX", ">7", ">0", "", ">7", ">0", "4.+3")
pch += small("DMIG", "KAAX", ">101", ">1", "", ">7", "", ">-1.0D+3", "", cont="+K1")
pch += small("+K1", ">101", ">1", "3.5+5")
pch += small("DMIG", "KAAX", ">101", ">2", "", ">101", ">1", ">1.25+1", "", cont="+K2")
pch += small("", ">101", ">2", "275000.")
# Fields that run into each other: C ends in column 56, A starts in column 57.
pch += small("DMIG", "KAAX", ">102", ">6", "", ">101", ">1", "-1.25+5", "", cont="+K3")
pch += small("+K3", ">101", ">2", "1.-3", "", ">102", ">6", "125000.5")
pch += "DMIG,MAAX,0,1,2,0,,,4\n"
pch += "DMIG,MAAX,7,0,,7,0,1.333333\n"
pch += "DMIG,MAAX,101,1,,101,1,2.25,,+M1\n"
pch += "+M1,101,2,.125\n"
pch += "DMIG,MAAX,101,2,,101,1,1.25-1,,+M2\n"
pch += "+M2,101,2,2.25\n"
pch += "DMIG\tMAAX\t102\t6\t\t102\t6\t.0625\n"
(HERE / "chain4.pch").write_text(pch)

# Large field: K as the lower triangle, D exponents, '*' continuations; a
# rectangular matrix PAX in between that the reader must skip.
lf = "$ 4-DOF reference model in large field. KAAX: symmetric, lower triangle.\n"
lf += large("DMIG*", "KAAX", ">0", ">6", ">2", cont="*KH")
lf += large("*KH", ">0", "", "", ">4")
lf += large("DMIG*", "KAAX", ">7", ">0", "", cont="*K1")
lf += large("*K1", ">7", ">0", ">4.000000000D+03", cont="*K2")
lf += large("*K2", ">101", ">1", "-1.00000000D+03")
lf += small("DMIG", "PAX", ">0", ">9", ">2", ">0", "", "", ">1")
lf += small("DMIG", "PAX", ">1", ">0", "", ">101", ">1", "1.0")
lf += large("DMIG*", "KAAX", ">101", ">1", "")
lf += large("*", ">101", ">1", "3.500000000D+05")
lf += large("*", ">101", ">2", "1.250000000D+01")
lf += large("*", ">102", ">6", "-1.25000000D+05")
lf += large("DMIG*", "KAAX", ">101", ">2", "")
lf += large("*", ">101", ">2", "2.750000000D+05")
lf += large("*", ">102", ">6", "1.0E-3")
lf += large("DMIG*", "KAAX", ">102", ">6", "")
lf += large("*", ">102", ">6", "1.250005000D+05")
lf += large("DMIG*", "MAAX", ">0", ">1", ">2")
lf += large("*", ">0", "", "", ">4")
for col, rows in [(("7", "0"), [("7", "0", "1.333333")]),
                  (("101", "1"), [("101", "1", "2.25"), ("101", "2", "1.25D-1")]),
                  (("101", "2"), [("101", "1", "0.125"), ("101", "2", "2.25")]),
                  (("102", "6"), [("102", "6", "6.25-2")])]:
    lf += large("DMIG*", "MAAX", ">" + col[0], ">" + col[1], "")
    for g, c, a in rows:
        lf += large("*", ">" + g, ">" + c, ">" + a)
(HERE / "chain4_large.pch").write_text(lf)

# ---- OUTPUT4 ASCII ---------------------------------------------------------
K = {(0, 0): "4000", (1, 0): "-1000", (1, 1): "350000", (2, 1): "12.5", (3, 1): "-125000",
     (2, 2): "275000", (3, 2): "0.001", (3, 3): "125000.5"}
M = {(0, 0): "1.333333", (1, 1): "2.25", (2, 1): "0.125", (2, 2): "2.25", (3, 3): "0.0625"}


def full(tri):
    out = {}
    for (i, j), v in tri.items():
        out[(i, j)] = v
        out[(j, i)] = v
    return out


def fortran(v, width, digits, letter="E"):
    """A decimal string in Fortran 1PEw.d form, exact for our short literals."""
    s = "%.*E" % (digits, float(v))
    return s.replace("E", letter).rjust(width)


def op4_header(ncol, nrow, form, mtype, name, per, width, digits, letter="E"):
    return "%8d%8d%8d%8d%-8s1P,%d%s%d.%d\n" % (ncol, nrow, form, mtype, name, per, letter,
                                               width, digits)


def op4_values(vals, per, width, digits, letter="E"):
    out = ""
    for k in range(0, len(vals), per):
        out += "".join(fortran(v, width, digits, letter) for v in vals[k:k + per]) + "\n"
    return out


def op4_dense(name, mat, n, form, mtype, per, width, digits, letter="E"):
    out = op4_header(n, n, form, mtype, name, per, width, digits, letter)
    for j in range(n):
        rows = [i for i in range(n) if (i, j) in mat]
        if not rows:
            continue
        r0, r1 = rows[0], rows[-1]
        vals = [mat.get((i, j), "0") for i in range(r0, r1 + 1)]
        out += "%8d%8d%8d\n" % (j + 1, r0 + 1, len(vals))
        out += op4_values(vals, per, width, digits, letter)
    out += "%8d%8d%8d\n" % (n + 1, 1, 1) + op4_values(["1.4142135623730951"], per, width, digits)
    return out


def op4_sparse(name, mat, n, form, bigmat, per, width, digits):
    out = op4_header(n, -n if bigmat else n, form, 2, name, per, width, digits)
    for j in range(n):
        rows = [i for i in range(n) if (i, j) in mat]
        if not rows:
            continue
        strings = []  # runs of consecutive rows
        for i in rows:
            if strings and strings[-1][-1] == i - 1:
                strings[-1].append(i)
            else:
                strings.append([i])
        words = sum(2 * len(s) for s in strings) + (2 if bigmat else 1) * len(strings)
        out += "%8d%8d%8d\n" % (j + 1, 0, words)
        for s in strings:
            L = 2 * len(s)
            if bigmat:
                out += "%8d%8d\n" % (L + 1, s[0] + 1)
            else:
                out += "%12d\n" % ((s[0] + 1) + ((L + 1) << 16))
            out += op4_values([mat[(i, j)] for i in s], per, width, digits)
    out += "%8d%8d%8d\n" % (n + 1, 1, 1) + op4_values(["1.4142135623730951"], per, width, digits)
    return out


# Dense: K double precision (type 2, 1P,3E23.16), M single precision (type 1,
# 1P,5E16.9) with D exponents.
(HERE / "chain4.op4").write_text(op4_dense("KAA", full(K), 4, 6, 2, 3, 23, 16) +
                                 op4_dense("MAA", full(M), 4, 6, 1, 5, 16, 9, "D"))
# Sparse: K non-BIGMAT strings, M BIGMAT strings.
(HERE / "chain4_sparse.op4").write_text(op4_sparse("KAA", full(K), 4, 6, False, 3, 23, 16) +
                                        op4_sparse("MAA", full(M), 4, 6, True, 3, 23, 16))

# ---- OUTPUT4 binary --------------------------------------------------------
import struct


def record(endian, payload):
    n = struct.pack(endian + "i", len(payload))
    return n + payload + n


def op4_binary(name, mat, n, form, mtype, endian="<", sparse=False, bigmat=False, bit64=False):
    """Fortran unformatted records with 4-byte markers and 4-byte integers (8-byte
    integers, words and a 16-byte name when bit64)."""
    real = "d" if mtype == 2 or bit64 else "f"
    wper = 2 if mtype == 2 and not bit64 else 1  # words per value
    ifmt = "q" if bit64 else "i"
    out = record(endian, struct.pack(endian + "4" + ifmt + ("16s" if bit64 else "8s"), n,
                                     -n if bigmat else n, form, mtype,
                                     name.ljust(16 if bit64 else 8).encode()))
    for j in range(n):
        rows = [i for i in range(n) if (i, j) in mat]
        if not rows:
            continue
        if not sparse:
            r0, r1 = rows[0], rows[-1]
            vals = [float(mat.get((i, j), "0")) for i in range(r0, r1 + 1)]
            body = struct.pack(endian + "3" + ifmt, j + 1, r0 + 1, wper * len(vals))
            body += struct.pack(endian + "%d%s" % (len(vals), real), *vals)
        else:
            strings = []
            for i in rows:
                if strings and strings[-1][-1] == i - 1:
                    strings[-1].append(i)
                else:
                    strings.append([i])
            data = b""
            words = 0
            for s in strings:
                L = wper * len(s)
                if bigmat:
                    data += struct.pack(endian + "2" + ifmt, L + 1, s[0] + 1)
                    words += L + 2
                else:
                    data += struct.pack(endian + ifmt, (s[0] + 1) + ((L + 1) << 16))
                    words += L + 1
                data += struct.pack(endian + "%d%s" % (len(s), real), *[float(mat[(i, j)]) for i in s])
            body = struct.pack(endian + "3" + ifmt, j + 1, 0, words) + data
        out += record(endian, body)
    out += record(endian, struct.pack(endian + "3" + ifmt, n + 1, 1, wper) +
                  struct.pack(endian + real, 2 ** 0.5))
    return out


(HERE / "chain4_bin.op4").write_bytes(op4_binary("KAA", full(K), 4, 6, 2) +
                                      op4_binary("MAA", full(M), 4, 6, 2, sparse=True))
(HERE / "chain4_bin_be.op4").write_bytes(op4_binary("KAA", full(K), 4, 6, 2, ">", sparse=True,
                                                    bigmat=True) +
                                         op4_binary("MAA", full(M), 4, 6, 1, ">"))
(HERE / "chain4_bin64.op4").write_bytes(op4_binary("KAA", full(K), 4, 6, 2, sparse=True, bit64=True) +
                                        op4_binary("MAA", full(M), 4, 6, 1, bit64=True))
