import { start } from "./app";

void start(document);
