"""The Python walkthrough's valuators (Examples/Walkthrough/walkthrough.py), off screen."""
import importlib.util
import os

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.join(HERE, "..", "..", "Examples", "Walkthrough", "walkthrough.py")

pytestmark = pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs an X display")


def load():
    spec = importlib.util.spec_from_file_location("walkthrough", SOURCE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture
def scene():
    wt = load()
    from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderWindowInteractor, vtkRenderer
    from physcam import vtkInteractorStylePhysicalCamera

    renderer = vtkRenderer()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(400, 300)
    window.AddRenderer(renderer)
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    style = vtkInteractorStylePhysicalCamera()
    style.SetDefaultRenderer(renderer)
    style.GetParameters().ApplyPreset("walk")
    return wt, interactor, renderer, style


def test_a_slider_moves_all_axes_keeping_their_ratios(scene):
    wt, interactor, renderer, style = scene
    p = style.GetParameters()
    p.SetViscousFriction(1.0, 2.0, 4.0)
    slider = wt.Slider(interactor, renderer, p, 1, wt.SLIDERS[1])
    assert slider.rep.GetValue() == pytest.approx(0.5)  # centred on the largest value
    slider.rep.SetValue(0.75)  # a decade up
    slider.moved(None, None)
    v = [0.0, 0.0, 0.0]
    p.GetViscousFriction(v)
    assert v == pytest.approx([10.0, 20.0, 40.0])
    assert "40 N s/m" in slider.rep.GetTitleText()


def test_the_left_end_means_none_for_thresholds(scene):
    wt, interactor, renderer, style = scene
    p = style.GetParameters()
    slider = wt.Slider(interactor, renderer, p, 2, wt.SLIDERS[2])
    slider.rep.SetValue(0.0)
    slider.moved(None, None)
    v = [1.0, 1.0, 1.0]
    p.GetThresholdForce(v)
    assert v == [0.0, 0.0, 0.0]
    assert slider.rep.GetTitleText().endswith("none")


def test_a_slider_follows_a_preset(scene):
    wt, interactor, renderer, style = scene
    p = style.GetParameters()
    slider = wt.Slider(interactor, renderer, p, 0, wt.SLIDERS[0])
    before = slider.rep.GetValue()
    assert p.ApplyPreset("explore")  # 4 kg instead of 1 kg
    slider.follow()
    assert slider.rep.GetValue() > before
    assert "4 kg" in slider.rep.GetTitleText()


def test_the_hud_shows_the_metaphor_and_the_regimes(scene):
    wt, interactor, renderer, style = scene
    hud = wt.Hud(renderer, style, 10.0)
    hud.update()
    text = hud.status.GetInput()
    assert text.startswith("walk")
    assert "regimes" in text and "10 fps" in text
