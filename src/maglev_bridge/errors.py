"""An error that names the config key it is about: raised where a model is built from its
config sections (``vehicle``), turned into a "config key '...'" refusal by ``pipeline.guards``
before any job."""


class ParameterError(ValueError):
    """A value a model cannot be built from: ``key`` dotted from its section (``train.l_s``)
    and the ``reason``; ``str`` is 'key: reason'."""

    def __init__(self, key: str, reason: str) -> None:
        super().__init__(f"{key}: {reason}")
        self.key, self.reason = key, reason
