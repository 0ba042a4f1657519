#!/usr/bin/env python3
"""The deployment files against the programs they start and against each other.

systemd units are verified by systemd-analyze (tests/package); what no tool here checks is
checked by this script:
- every option a unit, the Slurm script, a Kubernetes manifest or the container file passes to
  crashsweep, crashsweep-coordinator or crashsweep-worker is one that program's --help lists;
- the Kubernetes manifests hang together: selectors match their pods' labels, mounts name
  volumes, volumes name ConfigMaps that exist, the StatefulSet's Service is headless and selects
  it, the store and the secret lie on the volumes meant for them (the secret mounted so that
  --secret-file accepts it), the ConfigMap's Cyclone configuration is deploy/cyclonedds/unicast.xml
  with its peer the coordinator's stable per-pod DNS name;
- every Debian package the container file installs exists in the archive (apt-cache).
  check_deployment.py SOURCE_DIR BIN_DIR
"""
import re
import shlex
import subprocess
import sys
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import yaml

source = Path(sys.argv[1])
bin_dir = Path(sys.argv[2])
failures = []


def fail(what):
    failures.append(what)


def options_of(program):
    """The long options `program --help` lists (and those of its subcommands for crashsweep)."""
    help_text = subprocess.run([str(bin_dir / program), "--help"], capture_output=True,
                               text=True, check=True).stdout
    options = set(re.findall(r"(--[a-z][a-z0-9-]*)", help_text))
    if program == "crashsweep":
        for command in re.findall(r"^  ([a-z]+)\s", help_text.split("SUBCOMMANDS:")[-1], re.M):
            sub = subprocess.run([str(bin_dir / program), command, "--help"],
                                 capture_output=True, text=True).stdout
            options |= set(re.findall(r"(--[a-z][a-z0-9-]*)", sub))
    return options


known = {p: options_of(p) for p in ("crashsweep", "crashsweep-coordinator", "crashsweep-worker")}
checked_commands = 0


def check_command(argv, where):
    global checked_commands
    program = Path(argv[0]).name
    if program not in known:
        fail(f"{where}: runs {argv[0]}, not one of crashsweep's programs")
        return
    checked_commands += 1
    for word in argv[1:]:
        if word.startswith("--") and word.split("=")[0] not in known[program]:
            fail(f"{where}: {program} has no option {word}")


# systemd units: ExecStart's options
for unit in sorted((source / "deploy/systemd").glob("*.service")):
    for line in unit.read_text().splitlines():
        if line.startswith("ExecStart="):
            check_command(shlex.split(line.split("=", 1)[1]), unit.name)

# the Slurm script: the worker's options
slurm = (source / "deploy/slurm/crashsweep-workers.sbatch").read_text()
for option in re.findall(r"(--[a-z][a-z-]*)", slurm.split("exec srun", 1)[1].split("'", 2)[1]):
    if option not in known["crashsweep-worker"]:
        fail(f"crashsweep-workers.sbatch: crashsweep-worker has no option {option}")
checked_commands += 1

# the Kubernetes manifests
documents = []
for manifest in sorted((source / "deploy/kubernetes").glob("*.yaml")):
    for document in yaml.safe_load_all(manifest.read_text()):
        if document:
            documents.append((manifest.name, document))
kinds = {("v1", "Namespace"), ("v1", "ConfigMap"), ("v1", "Service"), ("apps/v1", "StatefulSet"),
         ("apps/v1", "Deployment")}
by_kind = {}
for name, document in documents:
    kind = (document.get("apiVersion"), document.get("kind"))
    if kind not in kinds:
        fail(f"{name}: {kind} is not a kind these manifests use")
    metadata = document.get("metadata", {})
    if not metadata.get("name"):
        fail(f"{name}: a {kind[1]} without a name")
    if kind[1] != "Namespace" and metadata.get("namespace") != "crashsweep":
        fail(f"{name}: {metadata.get('name')} is not in the crashsweep namespace")
    by_kind.setdefault(kind[1], {})[metadata.get("name")] = document
if "crashsweep" not in by_kind.get("Namespace", {}):
    fail("no Namespace crashsweep")

images = set()
for kind in ("StatefulSet", "Deployment"):
    for name, workload in by_kind.get(kind, {}).items():
        spec = workload["spec"]
        template = spec["template"]
        labels = template["metadata"].get("labels", {})
        for key, value in spec["selector"]["matchLabels"].items():
            if labels.get(key) != value:
                fail(f"{kind} {name}: its selector {key}={value} does not match its pods")
        pod = template["spec"]
        if not pod.get("securityContext", {}).get("runAsNonRoot"):
            fail(f"{kind} {name}: its pods may run as root")
        volumes = {v["name"]: v for v in pod.get("volumes", [])}
        claims = {c["metadata"]["name"] for c in spec.get("volumeClaimTemplates", [])}
        for container in pod["containers"]:
            images.add(container["image"])
            command = container["command"]
            check_command(command, f"{kind} {name}")
            mounts = {m["mountPath"]: m["name"] for m in container.get("volumeMounts", [])}
            for path, volume in mounts.items():
                if volume not in volumes and volume not in claims:
                    fail(f"{kind} {name}: mount {path} names no volume {volume}")

            def volume_of(file):
                for path, volume in mounts.items():
                    if file.startswith(path.rstrip("/") + "/"):
                        return volume, file[len(path.rstrip("/")) + 1:]
                return None, None

            env = {e["name"]: e.get("value") for e in container.get("env", [])}
            uri = env.get("CYCLONEDDS_URI", "")
            volume, key = volume_of(uri.removeprefix("file://"))
            config_map = volumes.get(volume, {}).get("configMap", {}).get("name")
            if config_map not in by_kind.get("ConfigMap", {}):
                fail(f"{kind} {name}: CYCLONEDDS_URI {uri} is on no ConfigMap of these manifests")
            elif key not in by_kind["ConfigMap"][config_map]["data"]:
                fail(f"{kind} {name}: ConfigMap {config_map} has no {key}")
            if "--secret-file" in command:
                secret_path = command[command.index("--secret-file") + 1]
                volume, key = volume_of(secret_path)
                secret = volumes.get(volume, {}).get("secret")
                if secret is None:
                    fail(f"{kind} {name}: --secret-file {secret_path} is on no Secret volume")
                elif secret.get("defaultMode", 0o644) & 0o027:
                    fail(f"{kind} {name}: the secret is mounted mode {secret.get('defaultMode', 0o644):o}, "
                         "which --secret-file refuses (others may read it, or its group write it)")
            else:
                fail(f"{kind} {name}: runs without the pool secret")
            if kind == "StatefulSet":
                store = command[command.index("--store") + 1]
                volume, _ = volume_of(store)
                if volume not in claims:
                    fail(f"StatefulSet {name}: the store {store} is not on a persistent volume claim")
            if kind == "Deployment":
                cpu = str(container.get("resources", {}).get("limits", {}).get("cpu", ""))
                if not cpu.isdigit():
                    fail(f"Deployment {name}: a whole CPU limit sets the worker's slots, not {cpu!r}")
if len(images) != 1:
    fail(f"the workloads run different images: {sorted(images)}")

for name, statefulset in by_kind.get("StatefulSet", {}).items():
    service = by_kind.get("Service", {}).get(statefulset["spec"]["serviceName"])
    if service is None:
        fail(f"StatefulSet {name}: no Service {statefulset['spec']['serviceName']}")
        continue
    if service["spec"].get("clusterIP") != "None":
        fail(f"Service {service['metadata']['name']}: not headless (clusterIP: None)")
    if not service["spec"].get("publishNotReadyAddresses"):
        fail(f"Service {service['metadata']['name']}: its name resolves only once the pod is ready")
    labels = statefulset["spec"]["template"]["metadata"]["labels"]
    for key, value in service["spec"]["selector"].items():
        if labels.get(key) != value:
            fail(f"Service {service['metadata']['name']}: does not select StatefulSet {name}'s pods")
    stable = f"{name}-0.{service['metadata']['name']}.crashsweep.svc.cluster.local"


def shape(element):
    """An element as tag, attributes, text and children, comments gone."""
    return (element.tag, dict(element.attrib), (element.text or "").strip(),
            [shape(child) for child in element])


packaged = ElementTree.fromstring((source / "deploy/cyclonedds/unicast.xml").read_bytes())
for name, config_map in by_kind.get("ConfigMap", {}).items():
    for key, text in config_map["data"].items():
        try:
            config = ElementTree.fromstring(text.encode())
        except ElementTree.ParseError as error:
            fail(f"ConfigMap {name}: {key} is not XML: {error}")
            continue
        peers = [p.get("address") for p in config.iter("{https://cdds.io/config}Peer")]
        if peers != [stable]:
            fail(f"ConfigMap {name}: peers {peers}, not the coordinator's pod {stable}")
        for peer in config.iter("{https://cdds.io/config}Peer"):
            peer.set("address", "${CRASHSWEEP_PEER}")
        if shape(config) != shape(packaged):
            fail(f"ConfigMap {name}: {key} is not deploy/cyclonedds/unicast.xml with its peer named")

# the container file: its packages exist in Debian
containerfile = (source / "deploy/container/Containerfile").read_text()
packages = set()
for install in re.findall(r"apt-get install ([^&]*)", containerfile.replace("\\\n", " ")):
    packages |= {w for w in install.split() if not w.startswith("-") and not w.startswith("/")}
# one query for all: apt-cache names each package it has, and says which it has not
shown = subprocess.run(["apt-cache", "show", "--no-all-versions", *sorted(packages)],
                       capture_output=True, text=True)
for package in sorted(packages - set(re.findall(r"^Package: (\S+)$", shown.stdout, re.M))):
    fail(f"Containerfile: no Debian package {package}")
if "cpack" not in containerfile:
    fail("Containerfile: does not build the package")

print(f"deployment: {checked_commands} commands, {len(documents)} manifests, "
      f"{len(packages)} container packages checked")
for failure in failures:
    print("FAIL:", failure, file=sys.stderr)
sys.exit(1 if failures else 0)
