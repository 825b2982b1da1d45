#!/usr/bin/env python3
"""Installs the built armtraj package into a site folder with its package metadata, or removes it again.

    install_package.py install BUILT_PACKAGE_DIR SITE_DIR
    install_package.py uninstall SITE_DIR

`install` copies the package folder (the extension module, the Python front, the stubs) to SITE_DIR/armtraj and writes
SITE_DIR/armtraj-<version>.dist-info (METADATA, INSTALLER, RECORD with each file's sha256 and size, top_level.txt),
the layout pip reads: `pip show armtraj` and `pip list` see it. `uninstall` removes exactly the files RECORD lists
whose content is still what was installed; a file changed since is kept and named (it is no longer ours to delete).
Exit 2 with one line on stderr for bad input (no built package, another installation in the way).
"""
import base64
import hashlib
import pathlib
import shutil
import sys

NAME = "armtraj"


def fail(message: str) -> None:
    print(f"install_package.py: {message}", file=sys.stderr)
    sys.exit(2)


def digest(path: pathlib.Path) -> str:
    raw = hashlib.sha256(path.read_bytes()).digest()
    return "sha256=" + base64.urlsafe_b64encode(raw).rstrip(b"=").decode("ascii")


def version_of(package: pathlib.Path) -> str:
    sys.path.insert(0, str(package.parent))
    try:
        import armtraj  # the built package itself: its version is the library's

        return armtraj.__version__
    finally:
        sys.path.pop(0)


def dist_infos(site: pathlib.Path) -> list:
    return sorted(site.glob(f"{NAME}-*.dist-info"))


def install(package: pathlib.Path, site: pathlib.Path) -> None:
    if not (package / "__init__.py").is_file():
        fail(f"{package}: no built package (run make build first)")
    target = site / NAME
    if target.exists() and not dist_infos(site):
        fail(f"{target} exists and was not installed by this script; remove it or choose another site folder")
    if dist_infos(site):
        uninstall(site)
    version = version_of(package)
    target.mkdir(parents=True)
    files = []
    for f in sorted(package.iterdir()):
        if f.is_file() and f.suffix in (".py", ".pyi", ".so", ".typed"):
            shutil.copy2(f, target / f.name)
            files.append(target / f.name)
    info = site / f"{NAME}-{version}.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(
        "Metadata-Version: 2.1\n"
        f"Name: {NAME}\nVersion: {version}\n"
        "Summary: Time-optimal, smooth, jerk-limited trajectories for industrial robot arms (SI units)\n"
        "License: see the armtraj source\nRequires-Python: >=3.11\nRequires-Dist: numpy\n",
        encoding="utf-8")
    (info / "INSTALLER").write_text("armtraj-make\n", encoding="utf-8")
    (info / "top_level.txt").write_text(f"{NAME}\n", encoding="utf-8")
    files += [info / "METADATA", info / "INSTALLER", info / "top_level.txt"]
    lines = [f"{p.relative_to(site)},{digest(p)},{p.stat().st_size}" for p in files]
    lines.append(f"{(info / 'RECORD').relative_to(site)},,")
    (info / "RECORD").write_text("\n".join(lines) + "\n", encoding="utf-8")
    print(f"installed {NAME} {version} into {site} ({len(files)} files, metadata {info.name})")


def uninstall(site: pathlib.Path) -> None:
    infos = dist_infos(site)
    if not infos:
        print(f"{NAME} is not installed in {site}: nothing to remove")
        return
    kept = []
    for info in infos:
        record = info / "RECORD"
        if not record.is_file():
            fail(f"{info}: no RECORD, so what belongs to the installation is unknown; nothing removed")
        for line in record.read_text(encoding="utf-8").splitlines():
            rel, hash_, _ = line.rsplit(",", 2)
            path = (site / rel).resolve()
            if site.resolve() not in path.parents or not path.is_file():
                continue
            if hash_ and digest(path) != hash_:
                kept.append(str(path))
                continue
            path.unlink()
        for folder in (info, site / NAME):
            for cache in folder.glob("__pycache__"):  # written by Python when the package was imported
                shutil.rmtree(cache)
            if folder.is_dir() and not any(folder.iterdir()):
                folder.rmdir()
    for path in kept:
        print(f"kept {path}: changed since it was installed", file=sys.stderr)
    print(f"removed {NAME} from {site}")


def main(argv: list) -> None:
    if len(argv) == 3 and argv[0] == "install":
        install(pathlib.Path(argv[1]).resolve(), pathlib.Path(argv[2]))
    elif len(argv) == 2 and argv[0] == "uninstall":
        uninstall(pathlib.Path(argv[1]))
    else:
        fail("usage: install_package.py install BUILT_PACKAGE_DIR SITE_DIR | uninstall SITE_DIR")


if __name__ == "__main__":
    main(sys.argv[1:])
