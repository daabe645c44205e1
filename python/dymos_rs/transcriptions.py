"""The transcriptions a phase is given, named and keyed as in Dymos."""


class _Transcription:
    """A collocation grid: ``num_segments`` uniform segments of polynomial ``order``."""

    kind = ""

    def __init__(self, num_segments=10, order=3, compressed=True, **options):
        if options:
            raise TypeError(
                f"{type(self).__name__}() got unknown option(s) {sorted(options)}; "
                "dymos_rs accepts num_segments, order and compressed"
            )
        if int(num_segments) != num_segments or num_segments < 1:
            raise ValueError(f"num_segments must be a positive integer, got {num_segments!r}")
        if int(order) != order or order < 1:
            raise ValueError(f"order must be a positive integer, got {order!r}")
        self.num_segments = int(num_segments)
        self.order = int(order)
        self.compressed = bool(compressed)

    def _spec(self):
        return (self.kind, self.num_segments, self.order, self.compressed)

    def __repr__(self):
        return (
            f"{type(self).__name__}(num_segments={self.num_segments}, order={self.order}, "
            f"compressed={self.compressed})"
        )


class Radau(_Transcription):
    """Radau pseudospectral collocation on flipped Legendre-Gauss-Radau nodes (Dymos' default)."""

    kind = "radau"


class GaussLobatto(_Transcription):
    """Gauss-Lobatto collocation: states at the discretization nodes, Hermite-interpolated defects."""

    kind = "gauss-lobatto"
