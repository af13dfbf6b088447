// Copies the licences of the bundled libraries beside the bundle (npm run build).
import { copyFileSync, mkdirSync } from "node:fs";

const target = "../service/viewer/static/licences";
mkdirSync(target, { recursive: true });
copyFileSync("node_modules/three/LICENSE", `${target}/three.LICENSE.txt`);
