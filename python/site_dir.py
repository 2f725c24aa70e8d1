# SPDX-License-Identifier: Apache-2.0
"""Prints where, under PREFIX, this Python finds packages, relative to PREFIX: the first of its
site directories in PREFIX/lib (Debian's lib/python3/dist-packages for /usr and
lib/python3.X/dist-packages for /usr/local, the user site for ~/.local, a virtual environment's
own), else where a Python installed at PREFIX would look (lib/python3.X/site-packages).
Usage: python3 site_dir.py PREFIX"""
import os
import site
import sys
import sysconfig

prefix = os.path.realpath(sys.argv[1])
for directory in site.getsitepackages() + [site.getusersitepackages()]:
    relative = os.path.relpath(os.path.realpath(directory), prefix)
    if relative.split(os.sep)[0] == "lib":
        print(relative)
        break
else:
    layout = sysconfig.get_path("purelib", "posix_prefix", vars={"base": prefix, "platbase": prefix})
    print(os.path.relpath(layout, prefix))
