# openapi-python-client settings for clients generated from openapi.json:
#   openapi-python-client generate --path openapi/openapi.json --config openapi/client-config.yaml
# The generator reads only JSON and octet-stream bodies; the pictures are binary, so they
# are read as bytes (a File with the PNG or GLB as its payload).
content_type_overrides:
  image/png: application/octet-stream
  model/gltf-binary: application/octet-stream
