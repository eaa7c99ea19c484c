"""The shipped AgvClosedLoop.ssp run by an SSP master, printing the plant's true pose at each 0.1 s as CSV.
Usage: ssp_closed_loop.py SSP SET STOP MASTER [RESOLUTION], MASTER `fmpy` (fmpy.ssp's loop with the components'
bindings, then the SSV set SET) or `libcosim` (cosim_ssp_execution_create, with the components' first bindings:
the paper set). RESOLUTION, for fmpy, rewrites the package's one encoder resolution (resources/encoder.ssv) first.

fmpy reads and validates every file against the SSP 1.0 schemas, but its loop applies only the set it is given:
bound_values() resolves the bindings (and any parameter mappings) into one set."""

import os
import sys
import tempfile
import zipfile

from lxml import etree

from helpers import fail

NS = {
    "ssm": "http://ssp-standard.org/SSP1/SystemStructureParameterMapping",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
}


def with_resolution(ssp, resolution):
    """A copy of the package whose encoder.ssv holds `resolution`."""
    copy = os.path.join(tempfile.mkdtemp(), os.path.basename(ssp))
    with zipfile.ZipFile(ssp) as src, zipfile.ZipFile(copy, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "resources/encoder.ssv":
                tree = etree.fromstring(data)
                for value in tree.iter("{*}Integer"):
                    value.set("value", str(resolution))
                data = etree.tostring(tree, xml_declaration=True, encoding="UTF-8")
            dst.writestr(item, data)
    return copy


def mapped(ssp, mapping_source, name, value):
    """(target name, value) of one parameter through an SSM file, its integer table applied."""
    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read(mapping_source))
    for entry in root.findall("ssm:MappingEntry", NS):
        if entry.get("source") != name:
            continue
        table = entry.find("ssc:IntegerMappingTransformation", NS)
        if table is not None:
            targets = {int(e.get("source")): int(e.get("target")) for e in table.findall("ssc:MapEntry", NS)}
            if int(value) not in targets:
                fail(f"{mapping_source}: no map entry for {name} = {value}")
            value = targets[int(value)]
        return entry.get("target"), value
    return name, value


def bound_values(ssp):
    """Every component's bindings, in order, as one fmpy parameter set of `component.variable` names."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

    with zipfile.ZipFile(ssp) as z:
        ssd_root = etree.fromstring(z.read("SystemStructure.ssd"))
    ssd = read_ssd(ssp)  # validates the SSD, every SSV and SSM it binds
    d = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
    values = {}
    for component, element in zip(ssd.system.elements, ssd_root.find(f"{d}System/{d}Elements")):
        for binding, xml_binding in zip(
            component.parameterBindings, element.findall(f"{d}ParameterBindings/{d}ParameterBinding")
        ):
            mappings = [m.get("source") for m in xml_binding.findall(f"{d}ParameterMapping")]
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    name, value = p.name, p.value
                    for source in mappings:
                        name, value = mapped(ssp, source, name, value)
                    values[f"{component.name}.{name}"] = Parameter(
                        name=f"{component.name}.{name}", type=p.type, value=value
                    )
    result = ParameterSet(name="bindings")
    result.parameters = list(values.values())
    return result


ssp, parameter_set, stop, master = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
steps = int(round(stop / 0.1))
if master == "fmpy":
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssv

    if len(sys.argv) > 5:
        ssp = with_resolution(ssp, int(sys.argv[5]))
    values = bound_values(ssp)
    print("bound:", " ".join(f"{p.name}={p.value}" for p in values.parameters))
    values.parameters += read_ssv(ssp, resource=f"resources/{parameter_set}.ssv").parameters
    print("t,x,y,theta")
    result = simulate_ssp(ssp, stop_time=stop + 0.05, step_size=0.1, parameter_set=values)
    # fmpy's rows hold the values after the step from their time: the pose at t + 0.1.
    for k, row in enumerate(result[:steps]):
        print(",".join(repr(float(v)) for v in [(k + 1) * 0.1, row["plant.x"], row["plant.y"], row["plant.theta"]]))
elif master == "libcosim":
    from fmpy import read_model_description
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    if parameter_set != "paper":
        fail("libcosim runs the default binding (the paper set) only")
    log_output_level(CosimLogLevel.WARNING)
    folder = tempfile.mkdtemp()
    zipfile.ZipFile(ssp).extractall(folder)
    # libcosim applies a component's first binding only (the paper set); the encoder resolution stays the FMUs'
    # own, which is the package's.
    # No step size: libcosim takes it from the SSD's OSP FixedStepAlgorithm annotation, as a cosim-cli user's run
    # of the file as it is would.
    ex = CosimExecution.from_ssp_file(ssp_path=folder)
    print("t,x,y,theta")
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer=observer)
    index = {info.name.decode(): info.index for info in ex.slave_infos()}
    pv = {v.name: v.valueReference for v in read_model_description(f"{folder}/resources/AgvPlant.fmu").modelVariables}
    for k in range(1, steps + 1):
        if not ex.step(step_count=1):
            fail(f"step {k} failed")
        p = observer.last_real_values(slave_index=index["plant"], variable_references=[pv["x"], pv["y"], pv["theta"]])
        print(",".join(repr(float(v)) for v in [k * 0.1, *p]))
else:
    fail(f"unknown master {master}")
