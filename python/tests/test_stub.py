"""The type stubs (psoplan/__init__.pyi, beside the module this imports) say what the module has:
every public name, class, method, property and attribute, with the same parameters (names,
kinds, which have defaults, annotations where the module has them), and nothing the module lacks.
The module's side is read from the objects: inspect.signature for the Python wrappers, the
signature line of __doc__ for pybind11's functions. So a change to the API that forgets the stub
fails here, whoever makes it."""
import __future__
import ast
import builtins
import inspect
import os
import re
import types
import typing

import psoplan

STUB = os.path.join(os.path.dirname(psoplan.__file__), "__init__.pyi")
KINDS = inspect.Parameter


class _OneSpelling(ast.NodeTransformer):
    """Optional[X] as X | None, Union[A, B] as A | B, List / Tuple / Dict / ... as list / tuple / dict."""
    BUILTIN = {"List": "list", "Tuple": "tuple", "Dict": "dict", "Set": "set", "FrozenSet": "frozenset", "Type": "type"}

    def visit_Name(self, node):
        return ast.Name(self.BUILTIN.get(node.id, node.id), ast.Load())

    def visit_Subscript(self, node):
        node = self.generic_visit(node)
        kind = node.value.id if isinstance(node.value, ast.Name) else None
        members = node.slice.elts if isinstance(node.slice, ast.Tuple) else [node.slice]
        if kind == "Optional":
            members = members + [ast.Constant(None)]
        elif kind != "Union":
            return node
        union = members[0]
        for member in members[1:]:
            union = ast.BinOp(union, ast.BitOr(), member)
        return union


def _text(expression):
    """An annotation's text in one spelling: psoplan's names unqualified, typing's bare, a
    quoted forward reference unquoted, Optional / Union / List ... as PEP 604 / 585 write them."""
    text = expression if isinstance(expression, str) else _object_text(expression)
    text = re.sub(r"\b(?:psoplan\._psoplan|psoplan|typing)\.", "", text)
    try:
        tree = ast.parse(text, mode="eval").body
    except SyntaxError:
        return text
    if isinstance(tree, ast.Constant) and isinstance(tree.value, str):
        return _text(tree.value)
    return ast.unparse(_OneSpelling().visit(tree))


def _object_text(annotation):
    if annotation is None or annotation is type(None):
        return "None"
    if isinstance(annotation, type):
        return annotation.__qualname__
    return repr(annotation)


class Parameter(typing.NamedTuple):
    name: str
    kind: inspect._ParameterKind
    has_default: bool
    annotation: typing.Optional[str]  # None: not annotated


class Signature(typing.NamedTuple):
    parameters: typing.List[Parameter]
    returns: typing.Optional[str]


# ---- the module's side ------------------------------------------------------------------------

def _from_inspect(function):
    signature = inspect.signature(function)
    parameters = [Parameter(p.name, p.kind, p.default is not p.empty,
                            None if p.annotation is p.empty else _text(p.annotation))
                  for p in signature.parameters.values()]
    returns = None if signature.return_annotation is signature.empty else _text(signature.return_annotation)
    return Signature(parameters, returns)


def _from_doc(name, function):
    """pybind11's signature line, `name(arg: type = default, ...) -> type`, read as a def (a
    property's getter has no name: `(arg0: type) -> type`)."""
    doc = function.__doc__ or ""
    if "Overloaded function." in doc:
        raise AssertionError(f"{name} is overloaded: this check reads one signature (give the stub @overload and "
                             "teach _from_doc the numbered signatures)")
    line = next((l for l in doc.splitlines() if l.startswith(f"{function.__name__}(")), None)
    if line is None:
        raise AssertionError(f"{name}: no signature in its __doc__ ({doc[:60]!r})")
    line = re.sub(r"=\s*<[^<>]*>", "= ...", line[len(function.__name__):])  # a default shown as <... at 0x...>
    return _from_stub_def(ast.parse(f"def f{line}: ...").body[0])


def module_signature(name, function):
    function = getattr(function, "__func__", function)  # a pybind11 instancemethod's function
    if inspect.isbuiltin(function):  # pybind11's: no __text_signature__, the signature is in __doc__
        return _from_doc(name, function)
    return _from_inspect(function)


def _is_imported(name, value):
    """A name the module imported (typing's Any, a module, a function from elsewhere), not its own."""
    if inspect.ismodule(value) or isinstance(value, __future__._Feature) or getattr(typing, name, None) is value:
        return True
    if inspect.isclass(value) or inspect.isroutine(value):
        return (getattr(value, "__module__", None) or "").split(".")[0] != "psoplan"
    return False


def module_names(module):
    return {name: value for name, value in vars(module).items()
            if (not name.startswith("_") or name in module.__all__) and not _is_imported(name, value)}


def _unwrap(member):
    if isinstance(member, (classmethod, staticmethod)):
        return member.__func__
    return member.fget if isinstance(member, property) else member


def _member_kind(member):
    if isinstance(member, property):
        return "property"
    if isinstance(member, classmethod):
        return "classmethod"
    if isinstance(member, staticmethod):
        return "staticmethod"
    if inspect.isroutine(member):
        return "method"
    return "attribute"  # a __slots__ entry, a pybind11 field, a class-level value


def class_members(cls):
    """The members a stub of cls must list: public ones, and dunder methods object does not have
    (__init__, __len__, __bool__, ...; __repr__ is object's, the stub may leave it out)."""
    members = {}
    for name, member in vars(cls).items():
        dunder = name.startswith("__") and name.endswith("__")
        if dunder and (not inspect.isroutine(member) or (name in dir(object) and name != "__init__")):
            continue
        if not dunder and name.startswith("_"):
            continue
        members[name] = member
    return members


# ---- the stub's side --------------------------------------------------------------------------

def _from_stub_def(definition):
    arguments = definition.args
    positional = arguments.posonlyargs + arguments.args
    defaults = [False] * (len(positional) - len(arguments.defaults)) + [True] * len(arguments.defaults)
    annotation = (lambda a: None if a.annotation is None else _text(ast.unparse(a.annotation)))
    parameters = [Parameter(a.arg, KINDS.POSITIONAL_ONLY if a in arguments.posonlyargs else KINDS.POSITIONAL_OR_KEYWORD,
                            d, annotation(a)) for a, d in zip(positional, defaults)]
    if arguments.vararg:
        parameters.append(Parameter(arguments.vararg.arg, KINDS.VAR_POSITIONAL, False, annotation(arguments.vararg)))
    parameters += [Parameter(a.arg, KINDS.KEYWORD_ONLY, d is not None, annotation(a))
                   for a, d in zip(arguments.kwonlyargs, arguments.kw_defaults)]
    if arguments.kwarg:
        parameters.append(Parameter(arguments.kwarg.arg, KINDS.VAR_KEYWORD, False, annotation(arguments.kwarg)))
    returns = None if definition.returns is None else _text(ast.unparse(definition.returns))
    return Signature(parameters, returns)


def _stub_kind(node):
    if isinstance(node, ast.ClassDef):
        return "class"
    if isinstance(node, ast.FunctionDef):
        decorators = {ast.unparse(d) for d in node.decorator_list}
        return next((k for k in ("property", "classmethod", "staticmethod") if k in decorators), "method")
    return "attribute"


def stub_names(body):
    """{name: node} of a module's or class's body: classes, defs, annotated and plain assignments."""
    names = {}
    for node in body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names[node.name] = node
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names[node.target.id] = node
        elif isinstance(node, ast.Assign):
            names.update((t.id, node) for t in node.targets if isinstance(t, ast.Name))
    return names


# ---- the comparison ---------------------------------------------------------------------------

def _self_named(signature):
    """A method's first parameter as `self`, whatever it is called (pybind11 calls it arg0)."""
    first = signature.parameters[0]._replace(name="self", annotation=None) if signature.parameters else None
    return signature._replace(parameters=[first] + signature.parameters[1:]) if first else signature


def _signature_problems(where, actual, stub, is_method):
    problems = []
    if is_method:
        actual, stub = _self_named(actual), _self_named(stub)
    shape = [(p.name, p.kind.name, p.has_default) for p in actual.parameters]
    stub_shape = [(p.name, p.kind.name, p.has_default) for p in stub.parameters]
    if shape != stub_shape:
        return [f"{where}: the module takes {_shown(actual)}, the stub says {_shown(stub)}"]
    for a, s in zip(actual.parameters, stub.parameters):
        if a.annotation is not None and a.annotation != s.annotation:
            problems.append(f"{where}: parameter {a.name} is {a.annotation} in the module, {s.annotation} in the stub")
    if actual.returns is not None and actual.returns != stub.returns:
        problems.append(f"{where}: returns {actual.returns} in the module, {stub.returns} in the stub")
    return problems


def _shown(signature):
    marks = {"VAR_POSITIONAL": "*", "VAR_KEYWORD": "**"}
    return "(" + ", ".join(marks.get(p.kind.name, "") + p.name + ("=..." if p.has_default else "")
                           + ("" if p.kind.name != "KEYWORD_ONLY" else " (keyword only)")
                           for p in signature.parameters) + ")"


def _member_problems(where, member, node):
    kind, stub_kind = _member_kind(member), _stub_kind(node)
    if kind != stub_kind:
        return [f"{where}: a {kind} in the module, a {stub_kind} in the stub"]
    if kind == "attribute":
        return []
    function = _unwrap(member)
    return _signature_problems(where, module_signature(where, function), _from_stub_def(node),
                               is_method=kind != "staticmethod")


def _class_problems(name, cls, node):
    problems = []
    bases = [b.__name__ for b in cls.__bases__ if b is not object]
    stub_bases = [_text(ast.unparse(b)) for b in node.bases]
    if bases != stub_bases:
        problems.append(f"{name}: bases {bases} in the module, {stub_bases} in the stub")
    members, stub_members = class_members(cls), stub_names(node.body)
    for missing in sorted(set(members) - set(stub_members)):
        problems.append(f"{name}.{missing}: in the module, not in the stub")
    for extra in sorted(set(stub_members) - set(members)):
        if not hasattr(cls, extra):  # the stub may spell out what a class inherits
            problems.append(f"{name}.{extra}: in the stub, not in the module")
    for member in sorted(set(members) & set(stub_members)):
        problems += _member_problems(f"{name}.{member}", members[member], stub_members[member])
    return problems


def _value_problems(name, value, node):
    if isinstance(node, ast.Assign):  # a type alias: the same type
        if _text(value) != _text(ast.unparse(node.value)):
            return [f"{name}: {_text(value)} in the module, {ast.unparse(node.value)} in the stub"]
        return []
    if not isinstance(node, ast.AnnAssign):
        return [f"{name}: a value in the module, a {_stub_kind(node)} in the stub"]
    declared = getattr(builtins, ast.unparse(node.annotation), None)
    if isinstance(declared, type) and not isinstance(value, declared):
        return [f"{name}: {type(value).__name__} in the module, {declared.__name__} in the stub"]
    return []


def _name_problems(name, value, node):
    if inspect.isclass(value):
        if not isinstance(node, ast.ClassDef):
            return [f"{name}: a class in the module, not in the stub"]
        return _class_problems(name, value, node)
    if inspect.isroutine(value):
        if not isinstance(node, ast.FunctionDef):
            return [f"{name}: a function in the module, not in the stub"]
        return _signature_problems(name, module_signature(name, value), _from_stub_def(node), is_method=False)
    return _value_problems(name, value, node)


def stub_problems(module, stub_source):
    """Every difference between the module's public API and the stub's, one line each."""
    names, stubbed = module_names(module), stub_names(ast.parse(stub_source).body)
    stubbed = {n: node for n, node in stubbed.items() if not n.startswith("_") or n in module.__all__}
    problems = [f"{n}: in the module, not in the stub" for n in sorted(set(names) - set(stubbed))]
    problems += [f"{n}: in the stub, not in the module" for n in sorted(set(stubbed) - set(names))]
    problems += [f"__all__: {n} is not in the module" for n in module.__all__ if not hasattr(module, n)]
    for name in sorted(set(names) & set(stubbed)):
        problems += _name_problems(name, names[name], stubbed[name])
    return problems


# ---- the tests --------------------------------------------------------------------------------

def _stub_source():
    with open(STUB, encoding="utf-8") as f:
        return f.read()


def test_the_stub_says_what_the_module_has():
    problems = stub_problems(psoplan, _stub_source())
    assert not problems, f"{STUB} and the module differ:\n  " + "\n  ".join(problems)


def test_the_stub_check_reads_every_public_class_and_function():
    names = module_names(psoplan)
    assert {"World", "Plan", "Check", "Scenario", "Circle", "InputError", "InputWarning", "load_scenario",
            "planners", "__version__", "Point", "Bounds"} <= set(names), sorted(names)
    assert not {"Any", "np", "json", "annotations", "Optional"} & set(names), sorted(names)
    assert {"__init__", "plan", "validate", "from_file", "robot_radius", "__len__"} <= set(class_members(psoplan.World))


def _edited(old, new):
    source = _stub_source()
    assert old in source, old
    return source.replace(old, new, 1)


def test_a_stub_that_differs_from_the_module_is_reported():
    cases = {
        # a keyword renamed, a parameter dropped, a default the module lacks
        ("seed: int = ...,", "random_seed: int = ...,"): "World.plan: the module takes",
        ("def validate(self, path: Any, start", "def validate(self, start"): "World.validate: the module takes",
        ("def __init__(self, x: float, y: float, R: float)", "def __init__(self, x: float, y: float, R: float = ...)"):
            "Circle.__init__: the module takes",
        # an annotation the module says otherwise, a return type
        ("def load_scenario(path: str,", "def load_scenario(path: bytes,"):
            "load_scenario: parameter path is str in the module, bytes in the stub",
        ("def planners() -> List[dict]", "def planners() -> dict"): "planners: returns list[dict] in the module",
        # names: one the module lacks, one the stub lacks, a method in place of a property, a base
        ("def planners()", "def batch() -> None: ...\ndef planners()"): "batch: in the stub, not in the module",
        ("    def prepare(self) -> None: ...\n", ""): "World.prepare: in the module, not in the stub",
        ("    @property\n    def ok(self)", "    def ok(self)"): "Plan.ok: a property in the module, a method",
        ("class InputError(ValueError)", "class InputError(Exception)"): "InputError: bases",
        ("    violation: Optional[str]\n", ""): "Check.violation: in the module, not in the stub",
        ("Bounds = Tuple[float, float, float, float]", "Bounds = Tuple[float, float]"): "Bounds: tuple[float, float, fl",
        ("__version__: str", "__version__: int"): "__version__: str in the module, int in the stub",
    }
    for (old, new), expected in cases.items():
        problems = stub_problems(psoplan, _edited(old, new))
        assert any(p.startswith(expected) for p in problems), (new, expected, problems)


def test_a_name_the_module_gains_without_a_stub_is_reported():
    module = types.ModuleType("psoplan")
    vars(module).update(vars(psoplan))

    def batch(inputs, *, threads: int = 1) -> dict:
        ...
    batch.__module__ = "psoplan"
    module.batch = batch
    problems = stub_problems(module, _stub_source())
    assert problems == ["batch: in the module, not in the stub"], problems
    stubbed = _edited("def planners()", "def batch(inputs, threads: int = ...) -> dict: ...\ndef planners()")
    assert stub_problems(module, stubbed) == [
        "batch: the module takes (inputs, threads=... (keyword only)), the stub says (inputs, threads=...)"]


def test_one_type_spelled_two_ways_is_the_same():
    assert _text("Optional[List[float]]") == _text("list[float] | None") == _text("typing.Optional[typing.List[float]]")
    assert _text("Union[int, str, None]") == _text("int | str | None")
    assert _text("'World'") == _text("psoplan._psoplan.World") == "World"
    assert _text("Optional[float]") != _text("float")


def _pybind_callables():
    for name, value in vars(psoplan._psoplan).items():
        if inspect.isclass(value):
            yield from ((f"{name}.{m}", _unwrap(v)) for m, v in class_members(value).items()
                        if _member_kind(v) != "attribute")
        elif inspect.isroutine(value):
            yield name, value


def test_every_pybind11_signature_is_read_from_its_doc():
    """What psoplan exposes from pybind11 directly (InputError today; more as the API grows) is
    read as the internal _psoplan module's functions, methods and properties are read here."""
    read = 0
    for name, function in _pybind_callables():
        function = getattr(function, "__func__", function)
        if not inspect.isbuiltin(function):
            continue  # pybind11's default __init__, a slot wrapper with a Python signature
        doc_line = next(l for l in function.__doc__.splitlines() if l.startswith(f"{function.__name__}("))
        signature = module_signature(name, function)
        assert [p.name for p in signature.parameters] == re.findall(r"(\w+):", doc_line.split(") ->")[0]), doc_line
        assert all(p.annotation for p in signature.parameters) and signature.returns, (name, signature)
        read += 1
    assert read >= 15, read
