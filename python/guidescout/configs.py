"""Finding a run's config: a YAML file, a folder holding config.yaml (a model
folder), or the name of a shipped model ("finding_treat", "spread",
"finding_treat_7x7_3", ...)."""
import os

from . import _core


def models_root():
    """The shipped models: inside the installed package, else the source tree's."""
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "models")
    return here if os.path.isdir(here) else os.path.join(_core.SOURCE_DIR, "models")


def resolve_config(config):
    """The path of the config file `config` names; ValueError when it names none."""
    if config is None:
        config = "finding_treat"
    if not isinstance(config, (str, os.PathLike)):
        raise ValueError(f"config: {config!r} is not a path or a model name")
    config = os.fspath(config)
    if os.path.isdir(config):
        path = os.path.join(config, "config.yaml")
    elif os.path.exists(config):
        path = config
    else:
        path = os.path.join(models_root(), config, "config.yaml")
    if not os.path.isfile(path):
        shipped = sorted(os.listdir(models_root())) if os.path.isdir(models_root()) else []
        raise ValueError(f"config: '{config}' is neither a config file, a folder with config.yaml, "
                         f"nor a shipped model ({', '.join(shipped)})")
    return path


def load_config(config=None):
    """The config `config` names, read and checked (ValueError: FILE:LINE:COL: KEY: what)."""
    return _core.load_config(resolve_config(config))


def model_dir_for(cfg, model):
    """The model folder to load: None for none; "auto": the config's, when it holds one."""
    if model is None:
        return None
    if model == "auto":
        return cfg.model_dir if os.path.isfile(os.path.join(cfg.model_dir, "scout1.safetensors")) else None
    if not os.path.isdir(model):
        raise ValueError(f"model: '{model}' is not a folder")
    return os.fspath(model)
