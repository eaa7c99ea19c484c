// ---- start ---------------------------------------------------------------------------------------------

const app = document.getElementById("app");
document.getElementById("loading").remove();
({ matrix: matrixPage, tune: tunePage, calibration: calibrationPage })[document.body.dataset.kind](app);
