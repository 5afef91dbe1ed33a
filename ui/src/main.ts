import { appVersion } from "./api";

const app = document.getElementById("app");
if (app) {
  app.textContent = "CurveLab";
  appVersion().then((v) => {
    app.dataset.version = v;
  });
}
